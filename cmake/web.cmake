# The browser build (emcmake cmake, Debian's emscripten): the dependencies
# of the browser-linkable core as header-only targets with the names the
# desktop build's find_package gives them. Emscripten's sysroot has its own
# C library, so /usr/include is never on the include path: only the
# header-only libraries the core uses are linked into one staged folder.
set(ST_WEB_INCLUDE ${CMAKE_BINARY_DIR}/host-include)
file(MAKE_DIRECTORY ${ST_WEB_INCLUDE})
foreach(dep fmt nlohmann glm fast_float gemmi tao stb msgpack msgpack.hpp xxhash.h xxh3.h)
  if(NOT EXISTS /usr/include/${dep})
    message(FATAL_ERROR "web build: /usr/include/${dep} is missing (bash scripts/install-deps.sh)")
  endif()
  file(CREATE_LINK /usr/include/${dep} ${ST_WEB_INCLUDE}/${dep} SYMBOLIC)
endforeach()

function(st_web_header_target name)
  add_library(${name} INTERFACE IMPORTED GLOBAL)
  target_include_directories(${name} SYSTEM INTERFACE ${ST_WEB_INCLUDE})
  target_compile_definitions(${name} INTERFACE ${ARGN})
endfunction()
st_web_header_target(fmt::fmt FMT_HEADER_ONLY=1)
st_web_header_target(nlohmann_json::nlohmann_json)
st_web_header_target(glm::glm)
st_web_header_target(PkgConfig::XXHASH XXH_INLINE_ALL=1)
st_web_header_target(PkgConfig::STB)
set_property(TARGET PkgConfig::STB APPEND PROPERTY INTERFACE_INCLUDE_DIRECTORIES ${ST_WEB_INCLUDE}/stb)
add_library(Threads::Threads INTERFACE IMPORTED GLOBAL)  # no threads: the page runs on one
set(FAST_FLOAT_INCLUDE ${ST_WEB_INCLUDE})
set(STB_INCLUDE_DIRS ${ST_WEB_INCLUDE}/stb)
# gemmi's headers are found through fmt's staged folder (st_template_io links st_core, st_core fmt).

# What a page has none of: files, HDF5, htslib, a headless EGL context, a
# window toolkit, the CLI, the tests and benchmarks (they run natively).
set(ST_WITH_HDF5 OFF CACHE BOOL "" FORCE)
set(ST_WITH_PUGIXML OFF CACHE BOOL "" FORCE)
set(ST_VIEWER OFF CACHE BOOL "" FORCE)
set(ST_TESTS OFF CACHE BOOL "" FORCE)
set(ST_BENCH OFF CACHE BOOL "" FORCE)

# Exceptions carry a bad file's error to the page: WebAssembly's own
# exception handling (no JavaScript trampolines around every call).
add_compile_options(-fwasm-exceptions)
add_link_options(-fwasm-exceptions)
