# A broken network setting for tests/docker/compose_team.sh isolated: every agent has no network
# at all, so the coordinator hears none of them and the run cannot finish.
version: "3.8"
services:
  agent-alice: {network_mode: none}
  agent-bob: {network_mode: none}
  agent-arm: {network_mode: none}
  agent-rover: {network_mode: none}
