#!/usr/bin/env bash
# The main command: installs what is missing, builds, and runs the default team — a coordinator,
# two human and two robot trust-agents and a task source as separate processes over DDS on
# loopback — then prints its summary. `--offline` runs the published experiments instead;
# `--compose` runs the same team as containers (docker/docker-compose.yml, images built from
# source; podman where no Docker daemon runs, set up by scripts/containers.sh).
set -euo pipefail
cd "$(dirname "$0")/.."

if [ "${1:-}" = "--compose" ]; then
  bash scripts/containers.sh
  host=$(bash scripts/containers.sh --host)
  [ -n "$host" ] && export DOCKER_HOST=$host
  compose=(docker-compose -p trustalloc-demo -f docker/docker-compose.yml)
  trap '"${compose[@]}" down -v >/dev/null 2>&1 || true' EXIT
  "${compose[@]}" build
  "${compose[@]}" up --exit-code-from coordinator
  echo
  "${compose[@]}" run --rm --no-deps -T coordinator \
    trustalloc team report --summary /var/lib/trustalloc/summary.json --check
  exit 0
fi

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
