# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(landloc VERSION 0.1.0 LANGUAGES CXX)

option(LANDLOC_BUILD_TESTS "Build the GoogleTest suite" ON)
option(LANDLOC_BUILD_BENCH "Build the benchmarks" ON)
option(LANDLOC_FUZZ "Build the libFuzzer targets in fuzz/ (clang) and only what they link" OFF)
# Host targets whose every file parses Eigen (sim/, eval/) or GoogleTest (tests/) compile those
# headers once: ≈ 1.3 s of each file's 3–10 s at -O3, a sixth of a clean build (CI builds twice).
# OFF checks that every file includes what it uses.
option(LANDLOC_PCH "Precompiled headers for the host libraries and tests" ON)

# Host code (sim/, eval/, apps/, tests) is C++20; core/ sets C++17 on its own target.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

if(LANDLOC_SANITIZE)
  # vptr checks need RTTI, which core/ never has (firmware rule): all other UBSan checks stay on.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()

if(LANDLOC_FUZZ)
  # Coverage instrumentation for libFuzzer in every library the fuzzers link; the fuzz targets
  # themselves add -fsanitize=fuzzer (fuzz/CMakeLists.txt). No vptr check: core/ has no RTTI.
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LANDLOC_FUZZ needs clang (libFuzzer): use the 'fuzz' preset")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
  add_subdirectory(core)
  add_subdirectory(sim)
  add_subdirectory(io)
  enable_testing()
  add_subdirectory(fuzz)
  return()
endif()

add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(eval)
add_subdirectory(io)
add_subdirectory(apps/landloc)

if(LANDLOC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LANDLOC_BUILD_BENCH)
  add_subdirectory(bench)
endif()
