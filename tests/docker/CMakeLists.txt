# The Docker team files, checked without a Docker engine. `ctest -L docker`.
# scripts/deps.sh installs docker-compose; without it this test fails rather than skips.
find_program(TRUSTALLOC_DOCKER_COMPOSE docker-compose)
if(NOT TRUSTALLOC_DOCKER_COMPOSE)
  set(TRUSTALLOC_DOCKER_COMPOSE docker-compose)
endif()
add_test(NAME docker.compose_config
         COMMAND ${TRUSTALLOC_DOCKER_COMPOSE} -f ${PROJECT_SOURCE_DIR}/docker/docker-compose.yml
                 config -q)
add_test(NAME docker.compose_covers_team
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_compose.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(docker.compose_config docker.compose_covers_team PROPERTIES LABELS docker)
