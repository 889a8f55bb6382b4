# The Docker team files, checked without a Docker engine. `ctest -L docker`.
find_program(TRUSTALLOC_DOCKER_COMPOSE docker-compose)
if(TRUSTALLOC_DOCKER_COMPOSE)
  add_test(NAME docker.compose_config
           COMMAND ${TRUSTALLOC_DOCKER_COMPOSE} -f ${PROJECT_SOURCE_DIR}/docker/docker-compose.yml
                   config -q)
else()
  # scripts/deps.sh installs docker-compose; without it the test reports "skipped", not "passed".
  add_test(NAME docker.compose_config
           COMMAND sh -c "echo 'docker-compose not found: install it (scripts/deps.sh)'; exit 77")
  set_tests_properties(docker.compose_config PROPERTIES SKIP_RETURN_CODE 77)
endif()

add_test(NAME docker.compose_covers_team
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_compose.sh ${PROJECT_SOURCE_DIR})

set_tests_properties(docker.compose_config docker.compose_covers_team PROPERTIES LABELS docker)
