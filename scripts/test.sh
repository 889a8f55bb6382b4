#!/usr/bin/env bash
# The test command: installs what is missing, configures, builds into build/, runs every test.
#   scripts/test.sh            # everything
#   scripts/test.sh -L unit    # extra arguments go to ctest
# The tests' scratch files (logs, summaries, scenarios) go to a directory of this run, removed
# when every test passed and kept, with its path printed, when one failed.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/deps.sh
cmake --preset default >/dev/null
cmake --build --preset default -j2
scratch=$(mktemp -d "${TMPDIR:-/tmp}/trustalloc-tests.XXXXXX")
if TMPDIR="$scratch" ctest --preset default "$@"; then
  rm -rf "$scratch"
else
  code=$?
  echo "test scratch files (logs, summaries) kept in $scratch" >&2
  exit "$code"
fi
