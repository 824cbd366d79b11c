# Benchmarks (Google Benchmark). Results go into docs/BENCHMARKS.md.
add_executable(st_bench bench_core.cpp)
target_link_libraries(st_bench PRIVATE st_query st_core st_io_files st_warnings_base benchmark::benchmark)
target_compile_definitions(st_bench PRIVATE ST_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
if(ST_RENDER)
  add_executable(st_bench_render bench_render.cpp)
  target_link_libraries(st_bench_render PRIVATE st_render st_frame st_molecule st_core st_io_files st_warnings_base benchmark::benchmark)
endif()
