# The Docker team files, checked without a Docker engine. `ctest -L docker`.
# scripts/deps.sh installs docker-compose; without it this test fails rather than skips.
find_program(TRUSTALLOC_DOCKER_COMPOSE docker-compose)
if(NOT TRUSTALLOC_DOCKER_COMPOSE)
  set(TRUSTALLOC_DOCKER_COMPOSE docker-compose)
endif()
add_test(NAME docker.compose_config
         COMMAND ${TRUSTALLOC_DOCKER_COMPOSE} -f ${PROJECT_SOURCE_DIR}/docker/docker-compose.yml
                 config -q)
add_test(NAME docker.compose_failover_config
         COMMAND ${TRUSTALLOC_DOCKER_COMPOSE} -f ${PROJECT_SOURCE_DIR}/docker/docker-compose.failover.yml
                 config -q)
add_test(NAME docker.compose_covers_team
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_compose.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(docker.compose_config docker.compose_failover_config docker.compose_covers_team
                     PROPERTIES LABELS docker)

# The team really run as containers (podman behind the Docker API where no Docker daemon runs,
# set up by scripts/containers.sh): to the end; with the primary coordinator killed mid-run; and,
# to show that these tests can fail, with the agents cut off the network. Each builds the
# `prebuilt` image from build/bin, so they need the services built first.
foreach(mode plain failover isolated)
  add_test(NAME docker.team_${mode}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compose_team.sh ${mode})
  set_tests_properties(docker.team_${mode} PROPERTIES LABELS docker TIMEOUT 600)
endforeach()
set_tests_properties(docker.team_isolated PROPERTIES ENVIRONMENT TRUSTALLOC_COMPOSE_DEADLINE=45)
