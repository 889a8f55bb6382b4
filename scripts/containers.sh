#!/usr/bin/env bash
# A container engine for the compose demo and the `docker` tests, where none runs: Debian's
# podman behind the Docker API socket that docker-compose drives. Idempotent; does nothing where
# a Docker daemon already answers. Needs root (CI and these machines run as root).
#   bash scripts/containers.sh        # then: export DOCKER_HOST=$(bash scripts/containers.sh --host)
#   bash scripts/containers.sh --host # prints the DOCKER_HOST to use ("" where Docker runs)
# What it does, each step only when needed:
#   1. installs podman, docker-compose, debootstrap and what rootful podman needs here;
#   2. sets two engine limits (below) in /etc/containers/containers.conf.d/50-trustalloc.conf;
#   3. builds the base image debian:12 (and tags debian:12-slim) with debootstrap, since no image
#      registry is reachable: `FROM debian:12` then uses it without pulling;
#   4. starts `podman system service` on /run/podman/podman.sock for docker-compose.
set -euo pipefail
cd "$(dirname "$0")/.."

socket=/run/podman/podman.sock

if docker info >/dev/null 2>&1 && [ -z "${DOCKER_HOST:-}" ]; then
  [ "${1:-}" = "--host" ] && exit 0
  echo "containers: a Docker engine runs here; nothing to set up"
  exit 0
fi
if [ "${1:-}" = "--host" ]; then
  echo "unix://$socket"
  exit 0
fi

# One setup at a time (ctest runs the docker tests in parallel, each calling this script).
lock=/var/lock/trustalloc-containers.lock
exec 9>"$lock"
flock -w 600 9 || { echo "containers: $lock still held after 600 s (fuser -v $lock)" >&2; exit 1; }

# 1. Packages.
packages=(podman debootstrap uidmap fuse-overlayfs slirp4netns netavark aardvark-dns
  containernetworking-plugins runc docker-compose curl)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "containers: installing ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" \
    >/dev/null
fi

# 2. Engine limits. Without them nothing starts on these machines:
#  - a container's default open-file and process limits above what the host grants root here:
#    "crun: setrlimit RLIMIT_NOFILE: Operation not permitted";
#  - crun refuses the host's cgroup layout: "crun: cgroups in hybrid mode not supported"; runc
#    runs it.
conf=/etc/containers/containers.conf.d/50-trustalloc.conf
if [ ! -f "$conf" ]; then
  mkdir -p "$(dirname "$conf")"
  cat >"$conf" <<'EOF'
# Written by trustalloc's scripts/containers.sh (why: see there).
[containers]
default_ulimits = ["nofile=20000:20000", "nproc=32768:32768"]

[engine]
runtime = "runc"
EOF
fi

# 3. The base image, from Debian's mirror (~60 s the first time).
if ! podman image exists debian:12; then
  echo "containers: building the base image debian:12 with debootstrap"
  root=$(mktemp -d /var/tmp/trustalloc-rootfs.XXXXXX)
  trap 'rm -rf "$root"' EXIT
  debootstrap --variant=minbase bookworm "$root" http://deb.debian.org/debian >/dev/null
  tar -C "$root" -c . | podman import - debian:12 >/dev/null 2>&1
  rm -rf "$root"
  trap - EXIT
fi
podman image exists debian:12-slim || podman tag debian:12 debian:12-slim

# 4. The Docker API for docker-compose. A service started by an earlier test run kept that run's
# TMPDIR (scripts/test.sh gives ctest a scratch one and removes it afterwards): with it gone,
# every build through the API fails with "500 Internal Server Error". Such a service is stopped
# and started anew, with a TMPDIR that stays.
for pid in $(pgrep -f "podman system service" || true); do
  tmp=$(tr '\0' '\n' <"/proc/$pid/environ" 2>/dev/null | sed -n 's/^TMPDIR=//p')
  if [ -n "$tmp" ] && [ ! -d "$tmp" ]; then
    echo "containers: restarting podman's service (its TMPDIR $tmp is gone)"
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    rm -f "$socket"
  fi
done
if ! curl -fsS --unix-socket "$socket" http://d/_ping >/dev/null 2>&1; then
  mkdir -p "$(dirname "$socket")"
  # 9>&-: the service must not inherit the lock, or it holds it for good and every later call
  # of this script waits on it. From /: it outlives this checkout, and conmon starts every
  # container from the service's working directory ("Failed to get working directory" once
  # that directory is gone).
  setsid nohup env --chdir=/ TMPDIR=/var/tmp podman system service --time=0 "unix://$socket" \
    >/var/log/podman-service.log 2>&1 9>&- &
  for _ in $(seq 1 100); do
    curl -fsS --unix-socket "$socket" http://d/_ping >/dev/null 2>&1 && break
    sleep 0.1
  done
  curl -fsS --unix-socket "$socket" http://d/_ping >/dev/null ||
    { echo "containers: podman's API did not come up (/var/log/podman-service.log)" >&2; exit 1; }
fi
echo "containers: podman $(podman version --format '{{.Client.Version}}') ready; export DOCKER_HOST=unix://$socket"
