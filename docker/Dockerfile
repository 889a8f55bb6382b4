# trustalloc services: one image with coordinator, trust-agent, task-source and the trustalloc CLI.
# Build from the repository root:  docker build -f docker/Dockerfile -t trustalloc:latest .
# (docker/docker-compose.yml does this for you.)

# ---- build: the full toolchain, Release build of the services only ---------------------------
FROM debian:12 AS build
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      cmake g++ make pkg-config \
      libeigen3-dev libyaml-cpp-dev libspdlog-dev libfmt-dev \
      libcli11-dev nlohmann-json3-dev \
      libgtest-dev libgmock-dev libbenchmark-dev \
      libfastrtps-dev libfastcdr-dev fastddsgen \
      libsqlite3-dev libssl-dev \
 && rm -rf /var/lib/apt/lists/*
WORKDIR /src
COPY . .
RUN cmake --preset default -DTRUSTALLOC_BUILD_TESTS=OFF -DTRUSTALLOC_BUILD_BENCHMARKS=OFF \
 && cmake --build --preset default -j2

# ---- base: the runtime's shared libraries and its user ----------------------------------------
# Debian 12 runtime packages of the -dev packages above (Eigen, CLI11 and nlohmann-json are
# header-only). libfastrtps2.9 pulls libfoonathan-memory, libtinyxml2 and libssl3 itself;
# fastdds-tools brings fast-discovery-server (docker/docker-compose.failover.yml).
FROM debian:12-slim AS base
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      libfastrtps2.9 libfastcdr1 libyaml-cpp0.7 libspdlog1.10 libfmt9 libsqlite3-0 \
      fastdds-tools \
 && rm -rf /var/lib/apt/lists/*
RUN useradd --system --uid 10001 --user-group --home-dir /var/lib/trustalloc \
      --shell /usr/sbin/nologin trustalloc \
 && mkdir -p /var/lib/trustalloc \
 && chown trustalloc:trustalloc /var/lib/trustalloc
COPY config/ /etc/trustalloc/
# The CLI looks for its default scenarios under the source tree it was built from (/src/config).
RUN mkdir -p /src && ln -s /etc/trustalloc /src/config
ENV FASTDDS_DEFAULT_PROFILES_FILE=/etc/trustalloc/qos/trustalloc.xml
WORKDIR /var/lib/trustalloc
# No ENTRYPOINT: each compose service names its binary, e.g.
#   command: ["coordinator", "--config", "/etc/trustalloc/team/coordinator.yaml"]
CMD ["trustalloc", "--help"]

# ---- prebuilt: the binaries of this checkout's build/ (a Debian 12 host), in seconds ----------
#   docker build -f docker/Dockerfile --target prebuilt -t trustalloc:latest .
FROM base AS prebuilt
COPY build/bin/coordinator build/bin/trust-agent build/bin/task-source build/bin/trustalloc \
     /usr/local/bin/
USER trustalloc

# ---- runtime (the default target): the binaries built in the first stage ----------------------
FROM base AS runtime
COPY --from=build /src/build/bin/coordinator /src/build/bin/trust-agent \
                  /src/build/bin/task-source /src/build/bin/trustalloc /usr/local/bin/
USER trustalloc
