# st_core: the genome model, file formats, generator. It links no graphics
# library and may include none (tests/layering checks the sources).
set(ST_EMBED_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_data.cpp)
add_custom_command(
  OUTPUT ${ST_EMBED_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${ST_EMBED_CPP} -DDATA=${PROJECT_SOURCE_DIR}/data
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_data.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/cmake/embed_data.cmake
          ${PROJECT_SOURCE_DIR}/data/genome/hg38.chrom.sizes
          ${PROJECT_SOURCE_DIR}/data/genome/gene_counts.tsv
          ${PROJECT_SOURCE_DIR}/data/pdb/1AOI.pdb
  COMMENT "Embedding data/genome")

add_library(st_core STATIC
  model/genome.cpp
  io/atomic_file.cpp
  io/text.cpp
  io/import.cpp
  io/native.cpp
  io/gss_reader.cpp
  io/gss_writer.cpp
  io/tdg_reader.cpp
  io/tdg_writer.cpp
  io/formats.cpp
  io/cache.cpp
  io/png.cpp
  io/fasta.cpp
  synth/hilbert.cpp
  synth/territories.cpp
  synth/generator.cpp
  analysis/genome_stats.cpp
  scale/params.cpp
  scale/semantic.cpp
  plan/build_plan.cpp
  plan/plan_json.cpp
  ${ST_EMBED_CPP})
target_include_directories(st_core PUBLIC ${PROJECT_SOURCE_DIR}/src PRIVATE ${FAST_FLOAT_INCLUDE})
target_link_libraries(st_core PUBLIC fmt::fmt Threads::Threads PRIVATE st_warnings nlohmann_json::nlohmann_json PkgConfig::XXHASH PkgConfig::STB PkgConfig::HTSLIB)

# st_molecule: the nucleosome template (gemmi reads PDB and mmCIF). Apart
# from st_core so that the readers' fuzz build (clang) does not compile
# gemmi, whose 0.5 headers clang rejects in C++20.
add_library(st_molecule STATIC molecule/template.cpp)
target_include_directories(st_molecule PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(st_molecule PUBLIC st_core PRIVATE st_warnings)

# st_frame: the frame layer (render plan + genome + viewport -> Frame), GL-free.
add_library(st_frame STATIC
  frame/build_frame.cpp
  frame/cache.cpp
  frame/colours.cpp
  frame/culler.cpp
  frame/frame_json.cpp
  frame/pick.cpp)
target_include_directories(st_frame PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(st_frame PUBLIC st_core PRIVATE st_molecule st_warnings glm::glm nlohmann_json::nlohmann_json)
