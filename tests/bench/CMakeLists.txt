# Google Benchmark programs (not tests: run them by hand, see docs/benchmarks.md).
find_package(benchmark REQUIRED)
add_executable(core_bench core_bench.cpp)
target_link_libraries(core_bench PRIVATE trustalloc::core benchmark::benchmark trustalloc_warnings)
