# ScaleTrotter: one continuous zoom through the human genome.
cmake_minimum_required(VERSION 3.25)
project(ScaleTrotter VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ST_WERROR "Treat warnings as errors" OFF)
option(ST_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ST_FUZZ "Build the libFuzzer targets (clang only)" OFF)
option(ST_TESTS "Build the tests" ON)
option(ST_BENCH "Build the benchmarks" ON)

# Warnings and sanitizers for every target of ours.
# st_warnings for product code; tests and benchmarks use st_warnings_base,
# which leaves out -Wconversion (their arithmetic mixes counts and doubles).
add_library(st_warnings_base INTERFACE)
target_compile_options(st_warnings_base INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
add_library(st_warnings INTERFACE)
target_link_libraries(st_warnings INTERFACE st_warnings_base)
target_compile_options(st_warnings INTERFACE -Wconversion -Wno-sign-conversion)
# GCC 12 reports false -Wrestrict overlaps inside std::string (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(st_warnings_base INTERFACE -Wno-restrict)
endif()
if(ST_WERROR)
  target_compile_options(st_warnings_base INTERFACE -Werror)
endif()
if(ST_FUZZ)
  # Everything is instrumented for coverage; the fuzz targets link libFuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ST_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Dependencies: Debian packages, listed in scripts/deps.txt.
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
find_path(FAST_FLOAT_INCLUDE fast_float/fast_float.h REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(src/core)
add_subdirectory(apps/cli)
if(ST_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(ST_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(ST_FUZZ)
  add_subdirectory(fuzz)
endif()
