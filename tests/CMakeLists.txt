# Unit and integration tests (GoogleTest), mirroring src/. Fixtures in tests/data.
add_executable(st_tests
  core/model/genome_test.cpp
  core/synth/hilbert_test.cpp
  core/synth/generator_test.cpp
  core/synth/fill_test.cpp
  core/analysis/genome_stats_test.cpp
  core/io/native_test.cpp
  core/io/gss_test.cpp
  core/io/tdg_test.cpp
  core/io/malformed_test.cpp
  core/io/memory_test.cpp
  core/io/bead_text_formats_test.cpp
  core/io/bead_binary_formats_test.cpp
  core/plan/plan_test.cpp
  core/molecule/template_test.cpp
  core/frame/frame_test.cpp
  core/frame/occlusion_test.cpp
  core/frame/view_sets_test.cpp
  core/frame/mask_cull_test.cpp
  core/frame/seen_now_test.cpp
  core/plot/colour_map_test.cpp
  core/plot/text_test.cpp
  core/plot/plot_test.cpp
  core/app/app_test.cpp
  core/track/track_test.cpp
  core/query/query_test.cpp
  core/query/picks_test.cpp)
target_link_libraries(st_tests PRIVATE st_query st_app st_track st_frame st_plot st_molecule st_io_files st_core st_warnings_base GTest::gtest_main)
target_compile_definitions(st_tests PRIVATE
  ST_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  ST_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
include(GoogleTest)
gtest_discover_tests(st_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The CLI as a user calls it: exit codes, messages, JSON.
add_test(NAME cli.end_to_end
  COMMAND ${CMAKE_COMMAND} -E env ST_BIN=$<TARGET_FILE:scaletrotter> ST_DATA=${CMAKE_CURRENT_SOURCE_DIR}/data
          ST_STRUCTURES=${PROJECT_SOURCE_DIR}/data/structures bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh)
# Tracks, highlights and gene tables on the command line (GL-free).
add_test(NAME cli.tracks
  COMMAND ${CMAKE_COMMAND} -E env ST_BIN=$<TARGET_FILE:scaletrotter> ST_DATA=${CMAKE_CURRENT_SOURCE_DIR}/data
          bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_track_test.sh)
# `scaletrotter query ...`: JSON keys, TSV files, exit codes.
add_test(NAME cli.query
  COMMAND ${CMAKE_COMMAND} -E env ST_BIN=$<TARGET_FILE:scaletrotter> ST_DATA=${CMAKE_CURRENT_SOURCE_DIR}/data
          bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_query_test.sh)
set_tests_properties(cli.query PROPERTIES TIMEOUT 600)
# The core may not include graphics or window headers.
add_test(NAME layering.core_has_no_gl
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.sh ${PROJECT_SOURCE_DIR})
# The poison headers (cmake/poison) work: a translation unit compiled with
# st_core's include directories, in their order, that includes a graphics or
# window header fails to compile with the poison's message. Each probe is a
# target outside "all" that the test builds (one at a time: one ninja).
foreach(h epoxy/gl.h GL/gl.h GLES3/gl3.h EGL/egl.h GLFW/glfw3.h imgui.h)
  string(MAKE_C_IDENTIFIER "${h}" id)
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/layering/probe_${id}.cpp
       CONTENT "// A core file that includes <${h}>: must not compile.\n#include <${h}>\nint st_layering_probe_${id};\n")
  add_library(st_layering_probe_${id} OBJECT EXCLUDE_FROM_ALL ${CMAKE_CURRENT_BINARY_DIR}/layering/probe_${id}.cpp)
  target_include_directories(st_layering_probe_${id} PRIVATE $<TARGET_PROPERTY:st_core,INCLUDE_DIRECTORIES>)
  add_test(NAME layering.poison.${id}
    COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target st_layering_probe_${id})
  set_tests_properties(layering.poison.${id} PROPERTIES
    PASS_REGULAR_EXPRESSION "ScaleTrotter layering: <${h}> included from src/core" RESOURCE_LOCK build_dir)
endforeach()
# The libraries a browser build links call no POSIX file function and no htslib.
set(ST_BROWSER_LIBS $<TARGET_FILE:st_core> $<TARGET_FILE:st_formats> $<TARGET_FILE:st_template_io> $<TARGET_FILE:st_molecule>
                    $<TARGET_FILE:st_plot> $<TARGET_FILE:st_track>)
if(TARGET st_frame)
  list(APPEND ST_BROWSER_LIBS $<TARGET_FILE:st_frame> $<TARGET_FILE:st_app> $<TARGET_FILE:st_query>)
endif()
add_test(NAME layering.browser_core_symbols
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_symbols.sh ${CMAKE_NM} ${ST_BROWSER_LIBS})

# GL tests: headless renders compared with goldens (label "gl").
if(ST_RENDER)
  add_executable(st_gl_tests render/golden_test.cpp render/sweep_test.cpp)
  target_link_libraries(st_gl_tests PRIVATE st_render st_frame st_molecule st_io_files st_core st_warnings_base GTest::gtest_main PkgConfig::EPOXY)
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

# The viewer in a real window under Xvfb: scripted replays (label gl).
add_executable(st_image_diff tools/image_diff.cpp)
target_link_libraries(st_image_diff PRIVATE st_io_files st_warnings_base)
if(TARGET st_viewer)
  add_test(NAME gl.viewer_scripted
    COMMAND ${CMAKE_COMMAND} -E env ST_BIN=$<TARGET_FILE:scaletrotter> ST_IMAGE_DIFF=$<TARGET_FILE:st_image_diff>
            ST_GOLDEN=${CMAKE_CURRENT_SOURCE_DIR}/golden ST_GOLDEN_OUT=${CMAKE_BINARY_DIR}/golden-out
            bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer_test.sh)
  set_tests_properties(gl.viewer_scripted PROPERTIES LABELS gl TIMEOUT 900)
endif()
