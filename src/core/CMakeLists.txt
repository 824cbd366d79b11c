# The core libraries. Those a browser (WebAssembly) build links need neither
# htslib nor POSIX file calls (no open/stat/mmap/popen, no cache directory):
#
#   st_core         model, synth, scale, plan, and the format readers and
#                   writers on bytes in memory (native, GSS, .3dg)
#   st_template_io  the nucleosome template reader on bytes (gemmi; C++17)
#   st_molecule     nucleosome frames, linker DNA, the built-in template
#   st_frame        the frame module (src/core/frame/*.cpp), when present
#   st_plot         figures (heat maps, line and bar plots) and colour maps
#   st_query        spatial queries (src/core/query)
#
# Everything that touches the file system is in st_io_files, which the CLI,
# the renderer, the tests and the benchmarks link: files and atomic writes,
# the path-based readers and writers, the genome cache, FASTA (htslib), PNG.
#
# None of them may include or link graphics or window libraries: cmake/poison
# comes first on their include path (a GL, EGL, GLFW or ImGui include is a
# compile error), and the check at the end of the configure fails on a link.
set(ST_POISON_DIR ${PROJECT_SOURCE_DIR}/cmake/poison)
set(ST_CORE_TARGETS "")
macro(st_core_library name)
  target_include_directories(${name} BEFORE PRIVATE ${ST_POISON_DIR})
  list(APPEND ST_CORE_TARGETS ${name})
endmacro()

set(ST_EMBED_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_data.cpp)
add_custom_command(
  OUTPUT ${ST_EMBED_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${ST_EMBED_CPP} -DDATA=${PROJECT_SOURCE_DIR}/data
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_data.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/cmake/embed_data.cmake
          ${PROJECT_SOURCE_DIR}/data/genome/hg38.chrom.sizes
          ${PROJECT_SOURCE_DIR}/data/genome/gene_counts.tsv
          ${PROJECT_SOURCE_DIR}/data/pdb/1AOI.pdb
          ${PROJECT_SOURCE_DIR}/data/genome/genes_GRCh38.tsv
          ${PROJECT_SOURCE_DIR}/data/genome/hg38.cytoBandIdeo.txt
          ${PROJECT_SOURCE_DIR}/data/presets/teaching.json
          ${PROJECT_SOURCE_DIR}/data/presets/expert.json
          ${PROJECT_SOURCE_DIR}/data/tracks/hg38.cpg_density_1mb.bedGraph
  COMMENT "Embedding data/genome")

add_library(st_core STATIC
  model/genome.cpp
  io/text.cpp
  io/import.cpp
  io/native_reader.cpp
  io/native_writer.cpp
  io/gss_reader.cpp
  io/gss_writer.cpp
  io/tdg_reader.cpp
  io/tdg_writer.cpp
  io/beads.cpp
  io/genome_writer.cpp
  synth/hilbert.cpp
  synth/territories.cpp
  synth/generator.cpp
  synth/fill.cpp
  analysis/genome_stats.cpp
  scale/params.cpp
  scale/params_json.cpp
  scale/semantic.cpp
  plan/build_plan.cpp
  plan/plan_json.cpp
  ${ST_EMBED_CPP})
target_include_directories(st_core PUBLIC ${PROJECT_SOURCE_DIR}/src PRIVATE ${FAST_FLOAT_INCLUDE})
target_link_libraries(st_core PUBLIC fmt::fmt Threads::Threads PRIVATE st_warnings nlohmann_json::nlohmann_json PkgConfig::XXHASH)
st_core_library(st_core)

# st_template_io: PDB/mmCIF/mmJSON bytes -> NucleosomeTemplate (gemmi, header
# only). C++17: gemmi 0.5's headers are rejected by clang in C++20, and the
# fuzz build (clang) compiles this reader.
add_library(st_template_io STATIC io/gemmi_read.cpp io/template_reader.cpp io/bead_pdb_reader.cpp)
set_target_properties(st_template_io PROPERTIES CXX_STANDARD 17)
# gemmi 0.5 shifts negative ints (ialpha4_id on bytes >= 0x80, the hash of a
# negative residue number): defined in C++20, undefined in C++17, which this
# reader must use. Under the sanitizers (fuzz, asan) that one check is off
# here; every other UBSan check stays on.
if(ST_FUZZ OR ST_SANITIZE)
  target_compile_options(st_template_io PRIVATE -fno-sanitize=shift-base)
endif()
target_include_directories(st_template_io PUBLIC ${PROJECT_SOURCE_DIR}/src PRIVATE ${FAST_FLOAT_INCLUDE})
target_link_libraries(st_template_io PUBLIC st_core PRIVATE st_warnings)
st_core_library(st_template_io)

# st_formats: every genome format on bytes in memory, and the detection and
# dispatch (load_genome_from_memory): the bead-model readers of the field's
# tools (core/io/bead_formats.hpp). The PDB/mmCIF bead reader is in
# st_template_io (gemmi); the HDF5 one (.cndb) in st_io_hdf5 where the build
# has HDF5 (ST_WITH_HDF5; a browser build has none and says so).
option(ST_WITH_HDF5 "read HDF5 .cndb trajectories (libhdf5)" ON)
# Chimera's .cmm markers are XML (pugixml, which Debian ships compiled for
# the host only: a browser build has no .cmm reader and says so).
option(ST_WITH_PUGIXML "read Chimera .cmm marker files (pugixml)" ON)
add_library(st_formats STATIC
  io/formats.cpp
  io/genome_reader.cpp
  io/ndb_reader.cpp
  io/n3d_reader.cpp
  io/nucle3d_reader.cpp
  io/sw_reader.cpp
  io/g3d_reader.cpp
  io/bead_pdb_span.cpp)
# stb's zlib decoder (.g3d) is header-only here: its include path, no library.
target_include_directories(st_formats PUBLIC ${PROJECT_SOURCE_DIR}/src PRIVATE ${FAST_FLOAT_INCLUDE} ${STB_INCLUDE_DIRS})
target_link_libraries(st_formats PUBLIC st_core PRIVATE st_template_io st_warnings fmt::fmt)
if(ST_WITH_PUGIXML)
  find_package(pugixml REQUIRED)
  target_sources(st_formats PRIVATE io/cmm_reader.cpp)
  target_compile_definitions(st_formats PRIVATE ST_WITH_PUGIXML=1)
  target_link_libraries(st_formats PRIVATE pugixml::pugixml)
endif()
if(ST_WITH_HDF5)
  find_package(HDF5 REQUIRED COMPONENTS C HL)
  add_library(st_io_hdf5 STATIC io/cndb_reader.cpp)
  target_include_directories(st_io_hdf5 PUBLIC ${PROJECT_SOURCE_DIR}/src PRIVATE ${HDF5_INCLUDE_DIRS})
  target_link_libraries(st_io_hdf5 PUBLIC st_core PRIVATE st_warnings nlohmann_json::nlohmann_json ${HDF5_HL_LIBRARIES} ${HDF5_C_LIBRARIES})
  target_compile_definitions(st_formats PRIVATE ST_WITH_HDF5=1)
  target_link_libraries(st_formats PRIVATE st_io_hdf5)
  st_core_library(st_io_hdf5)
endif()
st_core_library(st_formats)

# st_molecule: the nucleosome template placed along a fiber.
add_library(st_molecule STATIC molecule/template.cpp)
target_include_directories(st_molecule PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(st_molecule PUBLIC st_core st_template_io PRIVATE st_warnings)
st_core_library(st_molecule)

# st_plot: figures as RGBA images (heat maps, line and bar plots, colour
# bars) and colour maps, GL-free and file-free (the caller writes the PNG).
add_library(st_plot STATIC
  plot/colour_map.cpp
  plot/colour_map_data.cpp
  plot/text.cpp
  plot/draw.cpp
  plot/plot.cpp)
# stb_easy_font is header-only: its include path, no library.
target_include_directories(st_plot PUBLIC ${PROJECT_SOURCE_DIR}/src PRIVATE ${STB_INCLUDE_DIRS})
target_link_libraries(st_plot PUBLIC st_core PRIVATE st_warnings fmt::fmt)
st_core_library(st_plot)

# st_track: genomic tracks on bytes in memory (BED, bedGraph), format
# detection, and their means over the elements of a genome level. The
# bigWig reader needs a path (libBigWig): it is in st_io_files.
add_library(st_track STATIC track/track.cpp track/track_reader.cpp track/aggregate.cpp)
target_include_directories(st_track PUBLIC ${PROJECT_SOURCE_DIR}/src PRIVATE ${FAST_FLOAT_INCLUDE})
target_link_libraries(st_track PUBLIC st_core PRIVATE st_warnings fmt::fmt)
st_core_library(st_track)

# st_frame: the frame layer (render plan + genome + assets + viewport ->
# Frame), GL-free. It may link st_core and st_molecule, never st_io_files:
# no htslib, no POSIX file calls. The poison and link checks cover it.
add_library(st_frame STATIC
  frame/build_frame.cpp
  frame/cache.cpp
  frame/caption.cpp
  frame/colours.cpp
  frame/culler.cpp
  frame/mask_cull.cpp
  frame/occlusion.cpp
  frame/view_sets.cpp
  frame/seen_now.cpp
  frame/frame_json.cpp
  frame/pick.cpp)
target_include_directories(st_frame PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(st_frame PUBLIC st_core st_track PRIVATE st_plot st_molecule st_warnings glm::glm nlohmann_json::nlohmann_json)
st_core_library(st_frame)

# st_app: what the interactive viewer does that is not drawing: the camera
# controller (Navigator), input events to actions, the search box, the gene
# table and cytobands, the hover text, the script replay's parser and
# expectations. GL-free and window-free (the poison and link checks cover
# it), browser-linkable: apps/viewer and apps/web wire a window to it.
add_library(st_app STATIC
  app/genes.cpp
  app/search.cpp
  app/describe.cpp
  app/navigator.cpp
  app/input.cpp
  app/script.cpp
  app/motion.cpp
  app/hover.cpp
  app/camera_path.cpp)
target_include_directories(st_app PUBLIC ${PROJECT_SOURCE_DIR}/src PRIVATE ${FAST_FLOAT_INCLUDE})
target_link_libraries(st_app PUBLIC st_core st_frame PRIVATE st_warnings nlohmann_json::nlohmann_json)
st_core_library(st_app)

# st_query: spatial queries on a genome (regions, distances, the grid index,
# neighbours, distance and contact maps), GL-free and file-free like st_app,
# whose gene table and region words it uses.
add_library(st_query STATIC
  query/region.cpp
  query/spatial_index.cpp
  query/distance.cpp
  query/neighbours.cpp
  query/maps.cpp
  query/picks.cpp
  query/index_cache.cpp)
target_include_directories(st_query PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(st_query PUBLIC st_core st_app PRIVATE st_warnings fmt::fmt)
st_core_library(st_query)

if(NOT EMSCRIPTEN)  # a page has no files
# st_io_files: everything that opens, maps or writes files.
add_library(st_io_files STATIC
  io/files.cpp
  io/atomic_file.cpp
  io/file_readers.cpp
  io/file_writers.cpp
  io/template_file_reader.cpp
  io/cache.cpp
  io/directory_store.cpp
  io/fasta.cpp
  io/png_reader.cpp
  io/png_writer.cpp
  io/compressed_file.cpp
  track/track_files.cpp
  molecule/template_files.cpp)
target_include_directories(st_io_files PUBLIC ${PROJECT_SOURCE_DIR}/src PRIVATE ${FAST_FLOAT_INCLUDE})
target_link_libraries(st_io_files PUBLIC st_core st_formats st_template_io st_molecule st_track
                      PRIVATE st_warnings PkgConfig::XXHASH PkgConfig::STB PkgConfig::HTSLIB)
# bigWig tracks through libBigWig (Debian libbigwig-dev) where it is found;
# without it a bigWig is named as unreadable.
find_library(BIGWIG_LIBRARY NAMES BigWig)
find_path(BIGWIG_INCLUDE_DIR NAMES bigWig.h)
if(BIGWIG_LIBRARY AND BIGWIG_INCLUDE_DIR)
  target_sources(st_io_files PRIVATE track/bigwig_reader.cpp)
  target_include_directories(st_io_files PRIVATE ${BIGWIG_INCLUDE_DIR})
  target_link_libraries(st_io_files PRIVATE ${BIGWIG_LIBRARY})
  target_compile_definitions(st_io_files PRIVATE ST_WITH_BIGWIG=1)
  message(STATUS "bigWig tracks: ${BIGWIG_LIBRARY}")
else()
  message(STATUS "bigWig tracks: libBigWig not found (apt-get install libbigwig-dev); bigWig files are refused")
endif()
st_core_library(st_io_files)
endif()

# Configure-time layering check: no core library links a graphics or window
# library, directly or through another target; the browser-linkable ones
# (all but st_io_files) link no htslib and not st_io_files either.
set(ST_CORE_TARGETS ${ST_CORE_TARGETS} CACHE INTERNAL "core library targets")
function(st_check_core_links)
  foreach(core IN LISTS ST_CORE_TARGETS)
    set(todo ${core})
    set(done "")
    while(todo)
      list(POP_FRONT todo t)
      if(t IN_LIST done)
        continue()
      endif()
      list(APPEND done ${t})
      if(NOT TARGET ${t})
        continue()
      endif()
      get_target_property(aliased ${t} ALIASED_TARGET)
      if(aliased)
        list(APPEND todo ${aliased})
      endif()
      foreach(prop LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
        get_target_property(libs ${t} ${prop})
        if(NOT libs)
          continue()
        endif()
        foreach(lib IN LISTS libs)
          string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" lib "${lib}")
          string(REGEX MATCH "[^/]+$" leaf "${lib}")
          if(leaf MATCHES "(^|[:_./-]|^-l)(epoxy|EPOXY|EGL|GL|GLX|GLESv[0-9]|OpenGL|glfw|GLFW|glfw3|imgui|st_render)([:_./-]|$)")
            message(FATAL_ERROR "layering: ${core} links the graphics or window library '${lib}' (through ${t}); "
                                "src/core may not (docs/ARCHITECTURE.md, Rules)")
          endif()
          if(NOT core STREQUAL "st_io_files" AND leaf MATCHES "(^|[:_./-]|^-l)(HTSLIB|hts|st_io_files)([:_./-]|$)")
            message(FATAL_ERROR "layering: ${core} links '${lib}' (through ${t}); only st_io_files may touch files "
                                "or htslib, so that a browser build can link ${core}")
          endif()
          list(APPEND todo ${lib})
        endforeach()
      endforeach()
    endwhile()
  endforeach()
endfunction()
# Deferred to the end of the configure, after every target_link_libraries call.
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL st_check_core_links)
