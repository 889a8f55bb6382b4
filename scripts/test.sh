#!/usr/bin/env bash
# The test command: installs what is missing, configures, builds into build/, runs every test.
#   scripts/test.sh            # everything
#   scripts/test.sh -L unit    # extra arguments go to ctest
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/deps.sh
cmake --preset default >/dev/null
cmake --build --preset default -j2
ctest --preset default "$@"
