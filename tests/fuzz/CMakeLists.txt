# libFuzzer targets (clang, ASan + UBSan). Configured only by the `fuzz` preset
# (TRUSTALLOC_FUZZ=ON, build-fuzz/), which also compiles the libraries with
# -fsanitize=address,undefined -fsanitize=fuzzer-no-link. Run them with scripts/fuzz.sh;
# what each checks: README.md.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TRUSTALLOC_FUZZ needs clang++ (libFuzzer): cmake --preset fuzz")
endif()
if(NOT CMAKE_CXX_FLAGS MATCHES "fuzzer-no-link")
  message(WARNING "TRUSTALLOC_FUZZ without the fuzz preset: the libraries are not instrumented")
endif()

# `ctest --test-dir build-fuzz/tests/fuzz` runs every committed input once (see below).
enable_testing()

# Only on the fuzz targets: the libraries get the preset's flags. -Werror applies to this
# directory's code only (the libraries build without it here: TRUSTALLOC_WERROR stays OFF).
set(TRUSTALLOC_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)

function(trustalloc_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE ${TRUSTALLOC_FUZZ_FLAGS} -Werror)
  target_link_options(${name} PRIVATE ${TRUSTALLOC_FUZZ_FLAGS})
  target_compile_definitions(${name} PRIVATE TRUSTALLOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE trustalloc_warnings ${ARGN})
  # Seed corpus and regressions, each input run once, no fuzzing (ctest, see above).
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
  add_test(NAME fuzz.${name}.inputs
           COMMAND ${name} -runs=0 -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 ${inputs})
  set_tests_properties(fuzz.${name}.inputs PROPERTIES LABELS fuzz TIMEOUT 300)
endfunction()

# (1) the YAML loaders
trustalloc_fuzzer(fuzz_scenario trustalloc::config)
trustalloc_fuzzer(fuzz_negotiation_script trustalloc::config)

# (2) deserialisation and validation of every IDL sample type. convert.hpp is a private header
# of libs/dds: included from the source tree.
trustalloc_fuzzer(fuzz_samples trustalloc::dds trustalloc_idl trustalloc::config)
target_include_directories(fuzz_samples PRIVATE ${PROJECT_SOURCE_DIR}/libs/dds/src)

# (3) the negotiation mediator
trustalloc_fuzzer(fuzz_negotiation trustalloc::core)

# Writes the binary seed corpora (corpus/fuzz_samples, corpus/fuzz_negotiation); run once by
# hand when a message type changes: build-fuzz/bin/fuzz_make_seeds tests/fuzz/corpus
add_executable(fuzz_make_seeds make_seeds.cpp)
target_compile_options(fuzz_make_seeds PRIVATE -Werror)
target_compile_definitions(fuzz_make_seeds PRIVATE TRUSTALLOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(fuzz_make_seeds PRIVATE ${PROJECT_SOURCE_DIR}/libs/dds/src)
target_link_libraries(fuzz_make_seeds PRIVATE trustalloc_warnings trustalloc::dds trustalloc_idl
                                              trustalloc::config)
