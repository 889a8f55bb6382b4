#!/usr/bin/env bash
# Does a secured team assemble every time? Starts two secured teams STARTS times each (default
# 20) and reports, per team, how many starts assembled and finished, and how many DDS Security
# rejoins (a stalled handshake healed by leaving and joining again, docs/security.md) they took:
#   - config/scenarios/secure.yaml (4 agents, 6 participants with the adversaries), `team run`;
#   - the 10-agent team of `bench e2e --security` (12 participants), a short run.
#   scripts/secure-assembly.sh [STARTS]
# A benchmark of the machine as much as of the code (2 cores, every process on them): not a test.
set -euo pipefail
cd "$(dirname "$0")/.."
starts=${1:-20}
bin=build/bin
work=$(mktemp -d "${TMPDIR:-/tmp}/secure-assembly.XXXXXX")
trap 'rm -rf "$work"' EXIT

[ -d build/credentials/secure ] ||
  "$bin/trustalloc" security init --team config/scenarios/secure.yaml --out build/credentials/secure >/dev/null

ok=0 rejoins=0 most=0
for i in $(seq 1 "$starts"); do
  run="$work/team-$i"
  mkdir -p "$run"
  if "$bin/trustalloc" team run --scenario config/scenarios/secure.yaml --domain 74 \
    --summary "$run/summary.json" --logs "$run" --timeout 120 >"$run/out.txt" 2>&1; then
    ok=$((ok + 1))
  fi
  r=$(cat "$run"/*.log 2>/dev/null | grep -c "joining again" || true)
  rejoins=$((rejoins + r))
  [ "$r" -gt "$most" ] && most=$r
done
echo "secure.yaml (team run): $ok of $starts starts assembled and finished; $rejoins rejoins (at most $most in one start)"

ok=0 rejoins=0 most=0
for i in $(seq 1 "$starts"); do
  if "$bin/trustalloc" bench e2e --security --domain 70 --samples 10 --throughput-tasks 10 --json \
    >"$work/bench-$i.json" 2>"$work/bench-$i.err"; then
    ok=$((ok + 1))
  fi
  r=$(grep -c "joining again" "$work/bench-$i.err" || true)
  rejoins=$((rejoins + r))
  [ "$r" -gt "$most" ] && most=$r
done
echo "10 agents (bench e2e --security): $ok of $starts starts assembled and finished; $rejoins rejoins seen by the bench's own participant (at most $most in one start)"
