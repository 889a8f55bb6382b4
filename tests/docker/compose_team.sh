#!/usr/bin/env bash
# Runs the default team as containers with docker-compose and checks that it finished every task,
# none lost, none duplicated, and that `down -v` left nothing behind. `ctest -L docker`.
#   compose_team.sh plain      docker/docker-compose.yml, to the end
#   compose_team.sh failover   docker/docker-compose.failover.yml: the primary coordinator is
#                              killed (SIGKILL) after 60 tasks; the standby finishes the run
#   compose_team.sh isolated   plain with every agent cut off the network (tests/docker/
#                              isolated.override.yml): the run must NOT finish; passes when the
#                              check that passes for `plain` fails here
# The image is the `prebuilt` target (this checkout's build/bin), tagged per run; the engine is
# Docker where one runs, else podman set up by scripts/containers.sh.
set -euo pipefail
mode=${1:?usage: compose_team.sh plain|failover|isolated}
src=$(cd "$(dirname "$0")/../.." && pwd)
deadline=${TRUSTALLOC_COMPOSE_DEADLINE:-120}  # seconds for a run to finish

echo "compose_team: setting up the container engine"
bash "$src/scripts/containers.sh" >/dev/null
host=$(bash "$src/scripts/containers.sh" --host)
if [ -n "$host" ]; then
  export DOCKER_HOST=$host
  engine=podman
else
  engine=docker
fi
for b in coordinator trust-agent task-source trustalloc; do
  [ -x "$src/build/bin/$b" ] || { echo "compose_team: build/bin/$b is missing: build first" >&2; exit 1; }
done

project=trustalloc-test-$mode-$$
export TRUSTALLOC_IMAGE=localhost/trustalloc-test:$mode-$$
export TRUSTALLOC_IMAGE_TARGET=prebuilt
files=(-f "$src/docker/docker-compose.yml")
coordinator=coordinator
case $mode in
  failover) files=(-f "$src/docker/docker-compose.failover.yml"); coordinator=standby ;;
  isolated) files+=(-f "$src/tests/docker/isolated.override.yml") ;;
  plain) ;;
  *) echo "compose_team: unknown mode $mode" >&2; exit 2 ;;
esac
compose() { docker-compose -p "$project" "${files[@]}" "$@"; }
logs=$(mktemp -d "${TMPDIR:-/tmp}/compose-$mode.XXXXXX")

cleanup() {
  compose logs --no-color >"$logs/team.log" 2>&1 || true
  compose down -v --rmi all --remove-orphans >"$logs/down.log" 2>&1 || true
}
trap cleanup EXIT

# The tasks the coordinator has decided so far (its log names every negotiated task).
decided() { compose logs --no-color coordinator 2>/dev/null | grep -oE "task [0-9]+ " | tail -1 | grep -oE "[0-9]+" || true; }
# Waits until service $1's container has exited; 1 after the deadline.
wait_exit() {
  local id
  id=$(compose ps -q "$1")
  for _ in $(seq 1 "$deadline"); do
    [ "$($engine inspect -f '{{.State.Running}}' "$id" 2>/dev/null)" = "false" ] && return 0
    sleep 1
  done
  return 1
}

# Each phase is named as it starts: a test that times out says where it was.
echo "compose_team: building $TRUSTALLOC_IMAGE ($SECONDS s)"
compose build -q >"$logs/build.log" 2>&1 || { cat "$logs/build.log" >&2; exit 1; }
echo "compose_team: starting the team ($SECONDS s)"
started=$SECONDS
compose up -d >"$logs/up.log" 2>&1 || { cat "$logs/up.log" >&2; exit 1; }
echo "compose_team: waiting up to $deadline s for the $coordinator to exit ($SECONDS s)"
if [ "$mode" = failover ]; then
  for _ in $(seq 1 "$deadline"); do
    n=$(decided)
    [ -n "$n" ] && [ "$n" -ge 60 ] && break
    sleep 0.5
  done
  compose kill coordinator >/dev/null 2>&1
  echo "compose_team: killed the primary coordinator after task ${n:-?}"
fi
finished=yes
wait_exit "$coordinator" || finished=no
report=$(compose run --rm --no-deps -T --entrypoint trustalloc "$coordinator" \
  team report --summary /var/lib/trustalloc/summary.json --check 2>&1) && passed=yes || passed=no

if [ "$mode" = isolated ]; then
  if [ "$finished" = no ] && [ "$passed" = no ]; then
    echo "compose_team: agents off the network: the run did not finish in ${deadline} s and the check failed, as it must"
    exit 0
  fi
  echo "compose_team: agents off the network, yet the run finished and passed:" >&2
  printf '%s\n' "$report" >&2
  exit 1
fi

printf '%s\n' "$report"
if [ "$finished" = no ] || [ "$passed" = no ]; then
  echo "compose_team: the team did not finish every task (finished: $finished); logs in $logs" >&2
  exit 1
fi
echo "compose_team: $mode team finished in $((SECONDS - started)) s"
if [ "$mode" = failover ]; then
  # (Read whole first: `grep -q` would end the pipe early and, with pipefail, fail it.)
  compose logs --no-color standby >"$logs/standby.log" 2>&1 || true
  grep -q "took over as the active coordinator" "$logs/standby.log" ||
    { echo "compose_team: the standby never took over" >&2; exit 1; }
fi

# down -v leaves nothing of the project: no container, network or volume.
trap - EXIT
cleanup
left=$($engine ps -a -q --filter "label=com.docker.compose.project=$project"
  $engine network ls -q --filter "label=com.docker.compose.project=$project"
  $engine volume ls -q --filter "label=com.docker.compose.project=$project")
if [ -n "$left" ]; then
  echo "compose_team: left behind after down -v: $left" >&2
  exit 1
fi
rm -rf "$logs"
echo "compose_team: down -v left no container, network or volume"
