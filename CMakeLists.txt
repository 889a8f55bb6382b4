cmake_minimum_required(VERSION 3.22)
project(trustalloc VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(TRUSTALLOC_WERROR "Treat warnings as errors" OFF)
option(TRUSTALLOC_BUILD_TESTS "Build the tests" ON)
option(TRUSTALLOC_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# The fuzz build (preset `fuzz`, scripts/fuzz.sh; clang): the libraries and tests/fuzz only.
option(TRUSTALLOC_FUZZ "Build only the libraries and the libFuzzer targets of tests/fuzz" OFF)

add_library(trustalloc_warnings INTERFACE)
target_compile_options(trustalloc_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                     -Wnon-virtual-dtor -Wconversion-null)
if(TRUSTALLOC_WERROR)
  target_compile_options(trustalloc_warnings INTERFACE -Werror)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)

add_subdirectory(libs)

# TRUSTALLOC_FUZZ: the libFuzzer targets need the libraries only, so services/ and the other
# tests are not configured. With TRUSTALLOC_FUZZ OFF (the default) nothing here changes.
if(TRUSTALLOC_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(services)

if(TRUSTALLOC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
