#!/bin/sh
# Checks that docker/docker-compose.yml runs the whole default team:
#  - every agent id in config/scenarios/default.yaml has a service agent-<id> whose command
#    names /etc/trustalloc/team/agent-<id>.yaml, and config/team/agent-<id>.yaml says agent: <id>;
#  - every agent-* service is an agent of the scenario;
#  - every /etc/trustalloc/... file the compose file references exists under config/.
# Usage: check_compose.sh [SOURCE_DIR]   (default: the repository holding this script)
set -eu

src=${1:-"$(dirname "$0")/../.."}
scenario="$src/config/scenarios/default.yaml"
compose="$src/docker/docker-compose.yml"
failures=0

fail() {
  echo "check_compose: $*" >&2
  failures=$((failures + 1))
}

for f in "$scenario" "$compose"; do
  if [ ! -f "$f" ]; then
    echo "check_compose: missing $f" >&2
    exit 1
  fi
done

# Agent ids: the `id:` of each item of the top-level `agents:` list (flow or block style).
agent_ids=$(awk '
  /^agents:/ { inside = 1; next }
  inside && /^[^[:space:]#-]/ { inside = 0 }
  inside && (/^[[:space:]]*-[[:space:]]*\{?[[:space:]]*id:/ || /^[[:space:]]+id:/) {
    line = $0
    sub(/^.*id:[[:space:]]*/, "", line)
    gsub(/["\047]/, "", line)
    sub(/[[:space:],}#].*$/, "", line)
    if (line != "") print line
  }' "$scenario")
if [ -z "$agent_ids" ]; then
  echo "check_compose: no agent ids found in $scenario" >&2
  exit 1
fi

# Service names: the keys one level below the top-level `services:`.
services=$(awk '
  /^services:/ { inside = 1; indent = 0; next }
  inside && /^[^[:space:]#]/ { inside = 0 }
  inside && /^[[:space:]]+[A-Za-z0-9._-]+:/ {
    match($0, /^[[:space:]]+/)
    if (indent == 0) indent = RLENGTH
    if (RLENGTH == indent) { name = $0; sub(/^[[:space:]]+/, "", name); sub(/:.*/, "", name); print name }
  }' "$compose")

# The text of one service's block in the compose file.
service_block() {
  awk -v name="$1" '
    /^services:/ { inside = 1; indent = 0; next }
    inside && /^[^[:space:]#]/ { inside = 0 }
    inside && /^[[:space:]]+[A-Za-z0-9._-]+:/ {
      match($0, /^[[:space:]]+/)
      if (indent == 0) indent = RLENGTH
      if (RLENGTH == indent) {
        key = $0; sub(/^[[:space:]]+/, "", key); sub(/:.*/, "", key)
        current = key
      }
    }
    inside && current == name { print }' "$compose"
}

for id in $agent_ids; do
  if ! printf '%s\n' "$services" | grep -qx "agent-$id"; then
    fail "agent $id of $scenario has no service agent-$id in $compose"
  elif ! service_block "agent-$id" | grep -q "/etc/trustalloc/team/agent-$id\.yaml"; then
    fail "service agent-$id does not use /etc/trustalloc/team/agent-$id.yaml"
  fi
  team="$src/config/team/agent-$id.yaml"
  if [ ! -f "$team" ]; then
    fail "agent $id has no $team"
    continue
  fi
  declared=$(sed -n 's/^agent:[[:space:]]*["'\'']\{0,1\}\([^"'\'' #]*\).*/\1/p' "$team")
  if [ "$declared" != "$id" ]; then
    fail "$team says agent: '$declared', expected '$id'"
  fi
done

for service in $services; do
  case $service in
    agent-*)
      if ! printf '%s\n' "$agent_ids" | grep -qx "${service#agent-}"; then
        fail "service $service is not an agent of $scenario"
      fi
      ;;
  esac
done

referenced=$(grep -o '/etc/trustalloc/[A-Za-z0-9._/-]*' "$compose" | sort -u)
for path in $referenced; do
  if [ ! -f "$src/config/${path#/etc/trustalloc/}" ]; then
    fail "$compose references $path but config/${path#/etc/trustalloc/} does not exist"
  fi
done

if [ "$failures" -ne 0 ]; then
  echo "check_compose: $failures problem(s)" >&2
  exit 1
fi
echo "check_compose: $(printf '%s\n' "$agent_ids" | wc -l | tr -d ' ') agents, $(printf '%s\n' "$referenced" | wc -l | tr -d ' ') referenced config files: OK"
