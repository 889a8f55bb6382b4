#!/usr/bin/env bash
# Installs the Debian packages trustalloc builds and runs with, when any is missing.
# Idempotent: a machine that has them all costs one dpkg-query.
set -euo pipefail

TRUSTALLOC_PACKAGES=(
  cmake g++ make pkg-config
  libeigen3-dev libyaml-cpp-dev libspdlog-dev libfmt-dev
  libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libsqlite3-dev docker-compose procps iproute2
  # DDS Security (docs/security.md): certificate checks, `trustalloc security init`, and the
  # capture of the loopback traffic in tests/security
  libssl-dev openssl tcpdump
  # scripts/fuzz.sh: clang, its libFuzzer and sanitizer runtimes (only recommended by clang-14,
  # so named here), and llvm-symbolizer for readable crash stacks
  clang libclang-rt-14-dev llvm
  # scripts/format.sh (checked by .ci/run)
  clang-format
)

missing=()
for p in "${TRUSTALLOC_PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "deps: installing ${missing[*]}" >&2
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq || $SUDO apt-get update
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
