# libFuzzer targets for the text readers (configure with the fuzz preset).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (cmake --preset fuzz)")
endif()
foreach(name gss 3dg)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE st_core st_warnings_base)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
