#!/usr/bin/env bash
# The C++ of the tree in the style of .clang-format (Google, 100 columns).
#   scripts/format.sh           # rewrites every tracked .cpp/.hpp in place
#   scripts/format.sh --check   # changes nothing; lists what is not formatted, exits 1 if any
# .ci/run checks it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h')
if [ "${1:-}" = "--check" ]; then
  if ! clang-format --dry-run -Werror "${files[@]}" 2>/tmp/trustalloc-format.$$; then
    grep -oE '^[^ :]+:[0-9]+:[0-9]+: (warning|error)' /tmp/trustalloc-format.$$ | cut -d: -f1 | sort -u |
      sed 's/^/not formatted: /' >&2
    rm -f /tmp/trustalloc-format.$$
    echo "format: run scripts/format.sh" >&2
    exit 1
  fi
  rm -f /tmp/trustalloc-format.$$
  echo "format: ${#files[@]} files formatted"
else
  clang-format -i "${files[@]}"
fi
