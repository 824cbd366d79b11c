# Unit and integration tests (GoogleTest), mirroring src/. Fixtures in tests/data.
add_executable(st_tests
  core/model/genome_test.cpp
  core/synth/hilbert_test.cpp
  core/synth/generator_test.cpp
  core/analysis/genome_stats_test.cpp
  core/io/native_test.cpp
  core/io/gss_test.cpp
  core/io/tdg_test.cpp
  core/io/malformed_test.cpp
  core/plan/plan_test.cpp
  core/molecule/template_test.cpp
  core/frame/frame_test.cpp)
target_link_libraries(st_tests PRIVATE st_frame st_molecule st_core st_warnings_base GTest::gtest_main)
target_compile_definitions(st_tests PRIVATE
  ST_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  ST_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
include(GoogleTest)
gtest_discover_tests(st_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The CLI as a user calls it: exit codes, messages, JSON.
add_test(NAME cli.end_to_end
  COMMAND ${CMAKE_COMMAND} -E env ST_BIN=$<TARGET_FILE:scaletrotter> ST_DATA=${CMAKE_CURRENT_SOURCE_DIR}/data
          ST_STRUCTURES=${PROJECT_SOURCE_DIR}/data/structures bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh)
# The core may not include graphics or window headers.
add_test(NAME layering.core_has_no_gl
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.sh ${PROJECT_SOURCE_DIR})

# GL tests: headless renders compared with goldens (label "gl").
if(ST_RENDER)
  add_executable(st_gl_tests render/golden_test.cpp)
  target_link_libraries(st_gl_tests PRIVATE st_render st_frame st_molecule st_core st_warnings_base GTest::gtest_main PkgConfig::EPOXY)
  target_compile_definitions(st_gl_tests PRIVATE
    ST_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
    ST_GOLDEN_OUT_DEFAULT="${CMAKE_BINARY_DIR}/golden-out")
  gtest_discover_tests(st_gl_tests TEST_PREFIX "gl." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gl TIMEOUT 600 ENVIRONMENT LP_NUM_THREADS=2)
endif()
if(ST_RENDER)
  add_test(NAME gl.cli_render
    COMMAND ${CMAKE_COMMAND} -E env ST_BIN=$<TARGET_FILE:scaletrotter> ST_STRUCTURES=${PROJECT_SOURCE_DIR}/data/structures
            bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_render_test.sh)
  set_tests_properties(gl.cli_render PROPERTIES LABELS gl TIMEOUT 600)
endif()
