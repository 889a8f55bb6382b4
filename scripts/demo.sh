#!/usr/bin/env bash
# The main command: installs what is missing, builds, and runs the published [ATTA] experiment
# offline (case I and case II), printing its tables. The distributed team over DDS replaces this
# once it exists.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/deps.sh
cmake --preset default >/dev/null
cmake --build --preset default -j2 --target trustalloc

for scenario in scirep-case1 scirep-case2; do
  echo
  build/bin/trustalloc simulate --scenario "config/scenarios/${scenario}.yaml" \
    --plot "build/${scenario}-allocation.svg"
done
echo
build/bin/trustalloc converge --scenario config/scenarios/btm-convergence.yaml \
  --plot build/btm-convergence.svg
