# scaletrotter: the command line. Thin: parses input, calls st_core (files through st_io_files).
add_executable(scaletrotter main.cpp commands.cpp options.cpp render_commands.cpp scene.cpp assets.cpp builtin.cpp progress.cpp summary.cpp)
target_link_libraries(scaletrotter PRIVATE st_core st_io_files st_molecule st_frame st_render st_warnings CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json)
set_target_properties(scaletrotter PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
