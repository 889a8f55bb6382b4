#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz (preset `fuzz`: clang, ASan + UBSan, build-fuzz/) and
# runs each for a bounded time. What they check: tests/fuzz/README.md.
#   scripts/fuzz.sh          # 60 s per target
#   scripts/fuzz.sh 300      # 300 s per target
# First every input in tests/fuzz/regressions/<target>/ runs once (a crash found once stays
# fixed), then each target fuzzes a working copy of tests/fuzz/corpus/<target>/ in a scratch
# directory (the committed corpus is never written). One line per target with the inputs
# executed (stat::number_of_executed_units), then the total. Exits non-zero when a target or a
# regression crashed; the crash file and the log are named in the output.
# Environment: FUZZ_TARGETS="fuzz_samples ..." runs a subset; FUZZ_WORK=DIR keeps the scratch
# directory (corpora, logs, crash files) in DIR instead of a fresh one under $TMPDIR.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

seconds="${1:-60}"
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -lt 1 ]; then
  echo "usage: scripts/fuzz.sh [SECONDS_PER_TARGET]" >&2
  exit 2
fi

bash scripts/deps.sh
cmake --preset fuzz >/dev/null
cmake --build build-fuzz -j2

read -r -a targets <<<"${FUZZ_TARGETS:-fuzz_scenario fuzz_negotiation_script fuzz_samples fuzz_negotiation}"
work="${FUZZ_WORK:-$(mktemp -d "${TMPDIR:-/tmp}/trustalloc-fuzz.XXXXXX")}"
mkdir -p "$work/tmp"
export TMPDIR="$work/tmp"  # fuzz_scenario's base directories
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

# Per input: 10 s, 2 GB (a larger single allocation is reported as out-of-memory, not hidden).
common=(-timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048)
max_len() {
  case "$1" in
    fuzz_scenario|fuzz_negotiation_script) echo 8192 ;;
    fuzz_samples) echo 4096 ;;
    *) echo 2048 ;;
  esac
}

failed=0
total=0
summary=()
for t in "${targets[@]}"; do
  bin="$root/build-fuzz/bin/$t"
  [ -x "$bin" ] || { echo "fuzz: no such target $t" >&2; exit 2; }
  dir="$work/$t"
  mkdir -p "$dir/corpus" "$dir/artifacts"

  # Regressions: each on its own, so that every failing one is named.
  regressions=0 regressions_failed=0
  if [ -d "tests/fuzz/regressions/$t" ]; then
    for input in tests/fuzz/regressions/"$t"/*; do
      [ -f "$input" ] || continue
      case "$input" in *.md) continue ;; esac
      regressions=$((regressions + 1))
      log="$dir/regression-$(basename "$input").log"
      if ! "$bin" "${common[@]}" "$input" >"$log" 2>&1; then
        regressions_failed=$((regressions_failed + 1))
        failed=1
        echo "fuzz: REGRESSION FAILED: $t $input (log: $log)"
        grep -m1 -E "ERROR: |fuzz invariant|exception escaped|not a ConfigError" "$log" | sed 's/^/fuzz:   /' || true
      fi
    done
  fi

  # Fuzzing, on a working copy of the seed corpus.
  cp tests/fuzz/corpus/"$t"/* "$dir/corpus/"
  options=("${common[@]}" -max_total_time="$seconds" -print_final_stats=1 -max_len="$(max_len "$t")"
           -artifact_prefix="$dir/artifacts/")
  [ -f "tests/fuzz/$t.dict" ] && options+=(-dict="tests/fuzz/$t.dict")
  log="$dir/fuzz.log"
  echo "fuzz: $t for ${seconds}s (log: $log)"
  status=ok
  if ! "$bin" "${options[@]}" "$dir/corpus" >"$log" 2>&1; then
    status=CRASH
    failed=1
    crash=$(grep -m1 -o "Test unit written to .*" "$log" | sed 's/Test unit written to //' || true)
    echo "fuzz: CRASH in $t: ${crash:-see $log}"
    grep -m3 -E "ERROR: |fuzz invariant|exception escaped|not a ConfigError|SUMMARY" "$log" | sed 's/^/fuzz:   /' || true
  fi
  executed=$(grep -m1 -o "stat::number_of_executed_units: *[0-9]*" "$log" | grep -o "[0-9]*$" || echo 0)
  total=$((total + executed))
  summary+=("$(printf "%-26s %12d inputs  %-5s  regressions %d/%d passed" "$t" "$executed" "$status" \
               $((regressions - regressions_failed)) "$regressions")")
done

echo "fuzz: ---- $(date -u +%Y-%m-%dT%H:%M:%SZ), ${seconds}s per target, scratch: $work"
for line in "${summary[@]}"; do echo "fuzz: $line"; done
echo "fuzz: total executed: $total inputs"
if [ "$failed" -ne 0 ]; then
  echo "fuzz: FAILED (crash files and logs above)"
  exit 1
fi
echo "fuzz: no crash"
