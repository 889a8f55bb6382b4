# A trustalloc client written against Eclipse Cyclone DDS (C), independent of the project's own
# build: its types come from the project's IDL through Cyclone's idlc. docs/interop.md walks
# through it.
#
#   cmake -S examples/cyclone_client -B build-client && cmake --build build-client
cmake_minimum_required(VERSION 3.16)
project(trustalloc_cyclone_client LANGUAGES C)

find_package(CycloneDDS REQUIRED)

idlc_generate(TARGET trustalloc_cyclone_types
              FILES ${CMAKE_CURRENT_SOURCE_DIR}/../../idl/trustalloc.idl)

add_executable(trustalloc-client client.c)
target_compile_options(trustalloc-client PRIVATE -Wall -Wextra)
target_link_libraries(trustalloc-client PRIVATE trustalloc_cyclone_types CycloneDDS::ddsc)
