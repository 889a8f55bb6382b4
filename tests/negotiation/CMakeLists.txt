# Scripted negotiations, each on both transports: `ctest -L negotiation`. A script passes when
# `trustalloc negotiate` exits 0 (the outcome matches the script's `expect`); the DDS test also
# fails when its transcript differs from the in-memory one (`--transport both`). Over DDS every
# script gets its own domain id (90 + its position, at most 119) so that parallel runs never meet.
file(GLOB NEGOTIATION_SCRIPTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.yaml")
list(SORT NEGOTIATION_SCRIPTS)
set(domain 90)
foreach(script IN LISTS NEGOTIATION_SCRIPTS)
  get_filename_component(name "${script}" NAME_WE)
  add_test(NAME negotiation.core.${name}
           COMMAND trustalloc negotiate --script "${script}" --transport core)
  add_test(NAME negotiation.dds.${name}
           COMMAND trustalloc negotiate --script "${script}" --transport both --domain ${domain})
  set_tests_properties(negotiation.core.${name} PROPERTIES LABELS negotiation TIMEOUT 30)
  set_tests_properties(negotiation.dds.${name} PROPERTIES LABELS negotiation TIMEOUT 90)
  math(EXPR domain "${domain} + 1")
endforeach()
