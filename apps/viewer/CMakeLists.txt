# st_viewer: `scaletrotter view`, the interactive window. Thin: wires GLFW and
# Dear ImGui to st_app (navigation, input, search, hover text, scripts), the
# frame layer and the renderer. The only app code that includes GLFW or ImGui.
add_library(st_viewer STATIC viewer.cpp view_command.cpp panels.cpp loader.cpp)
target_include_directories(st_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(st_viewer PUBLIC st_cli_common st_app st_query
                      PRIVATE st_warnings nlohmann_json::nlohmann_json PkgConfig::GLFW PkgConfig::IMGUI PkgConfig::EPOXY ${CMAKE_DL_LIBS})
