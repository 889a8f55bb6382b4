#!/usr/bin/env bash
# The main command: installs what is missing, builds, and runs the default team — a coordinator,
# two human and two robot trust-agents and a task source as separate processes over DDS on
# loopback — then prints its summary. `--offline` runs the published experiments instead.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/deps.sh
cmake --preset default >/dev/null
cmake --build --preset default -j2 --target trustalloc coordinator trust-agent task-source

if [ "${1:-}" = "--offline" ]; then
  for scenario in scirep-case1 scirep-case2; do
    echo
    build/bin/trustalloc simulate --scenario "config/scenarios/${scenario}.yaml" \
      --plot "build/${scenario}-allocation.svg"
  done
  echo
  build/bin/trustalloc converge --scenario config/scenarios/btm-convergence.yaml \
    --plot build/btm-convergence.svg
  exit 0
fi

# A domain id of its own, so that a demo never joins another team on this machine.
domain=$(( 100 + $$ % 100 ))
build/bin/trustalloc team run --scenario config/scenarios/default.yaml \
  --summary build/demo-summary.json --domain "$domain"
