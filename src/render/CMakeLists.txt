# st_render: the only code that includes GL. It draws frames (src/core/frame).
set(ST_SHADERS_CPP ${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp)
file(GLOB ST_SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
add_custom_command(
  OUTPUT ${ST_SHADERS_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${ST_SHADERS_CPP} -DSHADERS=${PROJECT_SOURCE_DIR}/shaders
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake ${ST_SHADER_FILES}
  COMMENT "Embedding shaders/")
add_library(st_render STATIC
  depth_pyramid.cpp
  gl_context.cpp
  gl_util.cpp
  gpu_cache.cpp
  renderer.cpp
  scene_uniforms.cpp
  screen_passes.cpp
  sphere_pass.cpp
  targets.cpp
  template_pass.cpp
  ${ST_SHADERS_CPP})
target_include_directories(st_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
# The renderer sees the frame's data types only: st_frame is linked for its
# headers' types (and the pick resolution), not for the genome's traversal.
target_link_libraries(st_render PUBLIC st_frame PRIVATE st_warnings)
if(EMSCRIPTEN)
  # WebGL 2 through emscripten's GLES 3 (linked by the page, -sMAX_WEBGL_VERSION=2).
else()
  # The headless EGL context (the CLI, the tests) and GL through libepoxy.
  target_sources(st_render PRIVATE context.cpp)
  target_link_libraries(st_render PRIVATE PkgConfig::EPOXY PkgConfig::EGL)
endif()
