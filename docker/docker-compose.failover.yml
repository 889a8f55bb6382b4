# The default team through a Fast DDS Discovery Server container, with a hot-standby coordinator:
# kill the primary mid-run and the standby finishes the run (docs/reliability.md).
#   docker-compose -f docker/docker-compose.failover.yml up -d --build
#   docker-compose -f docker/docker-compose.failover.yml kill coordinator
# Every service finds the server by name (`discovery`) and passes its address to
# --discovery-server, which takes IPv4:PORT.
version: "3.8"

x-trustalloc: &trustalloc
  build:
    context: ..
    dockerfile: docker/Dockerfile
    target: ${TRUSTALLOC_IMAGE_TARGET:-runtime}
  image: ${TRUSTALLOC_IMAGE:-trustalloc:latest}
  volumes:
    - &config-mount ../config:/etc/trustalloc:ro
    - trustalloc-data:/var/lib/trustalloc
  environment:
    - SPDLOG_LEVEL=info
  restart: on-failure
  depends_on:
    - discovery

# `exec BINARY --config FILE ARGS...` with the discovery server's address appended.
x-through-discovery: &through-discovery
  entrypoint:
    - sh
    - -c
    - 'exec "$$0" "$$@" --discovery-server "$$(getent hosts discovery | cut -d" " -f1):11811"'

services:
  discovery:
    image: ${TRUSTALLOC_IMAGE:-trustalloc:latest}
    command: ["fast-discovery-server", "-i", "0", "-l", "0.0.0.0", "-p", "11811"]
    restart: on-failure

  coordinator:
    <<: [*trustalloc, *through-discovery]
    command: ["coordinator", "--config", "/etc/trustalloc/team/coordinator.yaml"]
    restart: "no"  # killed, it stays down: the standby takes over

  standby:
    <<: [*trustalloc, *through-discovery]
    command: ["coordinator", "--config", "/etc/trustalloc/team/coordinator.yaml", "--standby"]
    restart: "no"

  agent-alice:
    <<: [*trustalloc, *through-discovery]
    command: ["trust-agent", "--config", "/etc/trustalloc/team/agent-alice.yaml"]

  agent-bob:
    <<: [*trustalloc, *through-discovery]
    command: ["trust-agent", "--config", "/etc/trustalloc/team/agent-bob.yaml"]

  agent-arm:
    <<: [*trustalloc, *through-discovery]
    command: ["trust-agent", "--config", "/etc/trustalloc/team/agent-arm.yaml"]

  agent-rover:
    <<: [*trustalloc, *through-discovery]
    command: ["trust-agent", "--config", "/etc/trustalloc/team/agent-rover.yaml"]

  task-source:
    <<: [*trustalloc, *through-discovery]
    # 20 tasks a second: the run lasts long enough to kill the primary in the middle of it.
    command: ["task-source", "--config", "/etc/trustalloc/team/task-source.yaml", "--rate", "20"]
    depends_on:
      - discovery
      - coordinator
      - standby
      - agent-alice
      - agent-bob
      - agent-arm
      - agent-rover

volumes:
  trustalloc-data:
