# scaletrotter: the command line. Thin: parses input, calls st_core (files through st_io_files).
# st_cli_common: what the commands and the viewer share: the one option
# vocabulary (options, view_options), the built-in genome with progress,
# the assets, the headless scene.
add_library(st_cli_common STATIC options.cpp view_options.cpp overlay_options.cpp assets.cpp builtin.cpp progress.cpp)
target_include_directories(st_cli_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(st_cli_common PUBLIC st_core st_io_files st_molecule st_frame st_track st_plot st_app CLI11::CLI11 spdlog::spdlog
                      PRIVATE st_warnings nlohmann_json::nlohmann_json)
if(TARGET st_render)  # -DST_RENDER=OFF: no headless scene; render and tour say they are not built
  target_sources(st_cli_common PRIVATE scene.cpp)
  target_link_libraries(st_cli_common PUBLIC st_render)
  target_compile_definitions(st_cli_common PUBLIC ST_HAVE_RENDER=1)
endif()

add_executable(scaletrotter main.cpp commands.cpp render_commands.cpp query_commands.cpp summary.cpp)
target_link_libraries(scaletrotter PRIVATE st_cli_common st_query st_plot st_app st_warnings nlohmann_json::nlohmann_json)
if(TARGET st_viewer)
  target_link_libraries(scaletrotter PRIVATE st_viewer)
  target_compile_definitions(scaletrotter PRIVATE ST_HAVE_VIEWER=1)
endif()
set_target_properties(scaletrotter PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
