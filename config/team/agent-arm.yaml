# trust-agent "arm" of the Docker team (docker/docker-compose.yml); paths are as seen inside the container.
scenario: /etc/trustalloc/scenarios/default.yaml
domain: 0
qos: /etc/trustalloc/qos/trustalloc.xml
agent: arm
transport: udp
state: /var/lib/trustalloc/arm.db        # evidence and beliefs in SQLite: a restarted container resumes (docs/reliability.md)
