# st_render: the only code that includes GL. It draws render plans.
set(ST_SHADERS_CPP ${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp)
file(GLOB ST_SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
add_custom_command(
  OUTPUT ${ST_SHADERS_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${ST_SHADERS_CPP} -DSHADERS=${PROJECT_SOURCE_DIR}/shaders
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake ${ST_SHADER_FILES}
  COMMENT "Embedding shaders/")
add_library(st_render STATIC context.cpp gl_util.cpp renderer.cpp ${ST_SHADERS_CPP})
target_include_directories(st_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(st_render PUBLIC st_core st_molecule st_io_files PRIVATE st_warnings PkgConfig::EPOXY PkgConfig::EGL)
