# libFuzzer targets for the readers on bytes in memory (configure with the
# fuzz preset): GSS, .3dg, native (.stg), the nucleosome template and the
# PDB/mmCIF bead models (gemmi; st_template_io is compiled as C++17 because
# clang rejects gemmi 0.5's headers in C++20), and the bead-model formats of
# st_formats: .ndb, N3D, .nucle3d, Spacewalk .sw, .g3d and Chrom3D .cmm, and
# the view sets the frame layer keeps in the cache directory. The
# HDF5 .cndb reader has none: libhdf5 is not hardened against hostile files.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (cmake --preset fuzz)")
endif()
foreach(name gss 3dg native)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE st_core st_warnings_base)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_native PRIVATE PkgConfig::XXHASH)
add_executable(fuzz_template fuzz_template.cpp)
target_link_libraries(fuzz_template PRIVATE st_template_io st_core st_warnings_base)
target_link_options(fuzz_template PRIVATE -fsanitize=fuzzer)
foreach(name ndb n3d nucle3d sw g3d cmm)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE st_formats st_core st_warnings_base)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
add_executable(fuzz_view_sets fuzz_view_sets.cpp)
target_link_libraries(fuzz_view_sets PRIVATE st_frame st_core st_warnings_base)
target_link_options(fuzz_view_sets PRIVATE -fsanitize=fuzzer)
add_executable(fuzz_bead_pdb fuzz_bead_pdb.cpp)
target_link_libraries(fuzz_bead_pdb PRIVATE st_template_io st_core st_warnings_base)
target_link_options(fuzz_bead_pdb PRIVATE -fsanitize=fuzzer)
