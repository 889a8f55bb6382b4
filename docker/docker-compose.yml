# The default team (config/scenarios/default.yaml) as one container per process.
#   docker-compose -f docker/docker-compose.yml up --build
# Each service reads its config from config/team/ (mounted read-only at /etc/trustalloc).
version: "3.8"

x-trustalloc: &trustalloc
  build:
    context: ..
    dockerfile: docker/Dockerfile
    # runtime: built from source in the image (minutes); prebuilt: the binaries of build/ (seconds)
    target: ${TRUSTALLOC_IMAGE_TARGET:-runtime}
  image: ${TRUSTALLOC_IMAGE:-trustalloc:latest}
  volumes:
    - &config-mount ../config:/etc/trustalloc:ro
  environment:
    - SPDLOG_LEVEL=info
  restart: on-failure

services:
  coordinator:
    <<: *trustalloc
    command: ["coordinator", "--config", "/etc/trustalloc/team/coordinator.yaml"]
    volumes:
      - *config-mount
      - trustalloc-data:/var/lib/trustalloc

  agent-alice:
    <<: *trustalloc
    command: ["trust-agent", "--config", "/etc/trustalloc/team/agent-alice.yaml"]
    volumes:
      - *config-mount
      - trustalloc-data:/var/lib/trustalloc

  agent-bob:
    <<: *trustalloc
    command: ["trust-agent", "--config", "/etc/trustalloc/team/agent-bob.yaml"]
    volumes:
      - *config-mount
      - trustalloc-data:/var/lib/trustalloc

  agent-arm:
    <<: *trustalloc
    command: ["trust-agent", "--config", "/etc/trustalloc/team/agent-arm.yaml"]
    volumes:
      - *config-mount
      - trustalloc-data:/var/lib/trustalloc

  agent-rover:
    <<: *trustalloc
    command: ["trust-agent", "--config", "/etc/trustalloc/team/agent-rover.yaml"]
    volumes:
      - *config-mount
      - trustalloc-data:/var/lib/trustalloc

  task-source:
    <<: *trustalloc
    command: ["task-source", "--config", "/etc/trustalloc/team/task-source.yaml"]
    depends_on:
      - coordinator
      - agent-alice
      - agent-bob
      - agent-arm
      - agent-rover

volumes:
  # /var/lib/trustalloc: the coordinator's summary.json and each agent's <id>.db (its SQLite
  # state), kept across runs until `down -v`.
  trustalloc-data:
