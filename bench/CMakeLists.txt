# Benchmarks (Google Benchmark). Results go into docs/BENCHMARKS.md.
add_executable(st_bench bench_core.cpp)
target_link_libraries(st_bench PRIVATE st_core st_warnings_base benchmark::benchmark)
target_compile_definitions(st_bench PRIVATE ST_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
