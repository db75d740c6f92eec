# SPDX-License-Identifier: MIT
# Bare-metal build of core/ for the Crazyflie's STM32F405:
#   cmake -S ports/cortex-m4 -B build/cortex-m4 -DCMAKE_TOOLCHAIN_FILE=ports/cortex-m4/toolchain-cortex-m4.cmake
# Builds core/ as a static library and fails if it references heap allocation or exceptions;
# then links the test programs (programs.cmake) and the instruction-count bench into images for
# qemu's netduinoplus2, each checked the same way.
cmake_minimum_required(VERSION 3.25)
project(landloc_cortex_m4 LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

set(LANDLOC_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)
set(LANDLOC_SHARED_DATA "${LANDLOC_ROOT}/../shared/data" CACHE PATH "shared/data with the real DW1000 recordings")
# core/ depends on Eigen (header only, fixed-size types); the cross build takes the host's headers.
find_path(LANDLOC_EIGEN_INCLUDE_DIR Eigen/Core PATHS /usr/include/eigen3 NO_CMAKE_FIND_ROOT_PATH)
set(LANDLOC_MCU_WARNINGS -Wall -Wextra -Werror -Wdouble-promotion -Wconversion -Wno-sign-conversion)

file(GLOB_RECURSE LANDLOC_CORE_SOURCES CONFIGURE_DEPENDS ${LANDLOC_ROOT}/core/*.cpp)
add_library(landloc_core_m4 STATIC ${LANDLOC_CORE_SOURCES})
target_include_directories(landloc_core_m4 PUBLIC ${LANDLOC_ROOT})
if(LANDLOC_EIGEN_INCLUDE_DIR)
  target_include_directories(landloc_core_m4 SYSTEM PUBLIC ${LANDLOC_EIGEN_INCLUDE_DIR})
endif()
target_compile_options(landloc_core_m4 PRIVATE -Wall -Wextra -Werror -Wdouble-promotion)
# Every function's stack frame, next to its object (*.su): check_stack_frames.sh (ctest
# mcu_filter_stack_frames) holds the filter's to 512 B.
target_compile_options(landloc_core_m4 PRIVATE -fstack-usage)
# Firmware build: no asserts (newlib's __assert_func pulls in abort, stdio and the syscalls),
# no Eigen heap and no SIMD (the M4 has none).
target_compile_definitions(landloc_core_m4 PUBLIC NDEBUG EIGEN_NO_DEBUG EIGEN_NO_MALLOC EIGEN_DONT_VECTORIZE)

# The firmware rules, checked on what the compiler really emitted.
add_custom_command(TARGET landloc_core_m4 POST_BUILD
  COMMAND ${CMAKE_COMMAND} -DNM=arm-none-eabi-nm -DSIZE=arm-none-eabi-size -DOBJDUMP=arm-none-eabi-objdump
          -DLIB=$<TARGET_FILE:landloc_core_m4>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.cmake
  VERBATIM)

# --- Images for qemu-system-arm -M netduinoplus2 (runtime/: vectors, reset, semihosting) ---
add_library(landloc_mcu_runtime STATIC runtime/startup.cpp runtime/semihosting.cpp runtime/report.cpp)
target_include_directories(landloc_mcu_runtime PUBLIC ${LANDLOC_ROOT})
target_compile_options(landloc_mcu_runtime PRIVATE ${LANDLOC_MCU_WARNINGS})
set(LANDLOC_MCU_LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/runtime/stm32f405.ld)

# Host compiler for the build-time generators (the toolchain file only sets the cross one).
find_program(LANDLOC_HOST_CXX NAMES c++ g++ REQUIRED)

# An ELF image from `sources` + the runtime + core/, no startup files, newlib-nano without any
# syscall stubs (so a printf or malloc that needs _sbrk cannot link), checked like the library.
function(landloc_mcu_image target)
  add_executable(${target} ${ARGN})
  set_target_properties(${target} PROPERTIES SUFFIX .elf)
  target_compile_options(${target} PRIVATE ${LANDLOC_MCU_WARNINGS})
  # The runtime twice: its startup needs landloc_program_main from report.cpp, in the same archive.
  target_link_libraries(${target} PRIVATE landloc_mcu_runtime landloc_core_m4 landloc_mcu_runtime)
  target_link_options(${target} PRIVATE -T${LANDLOC_MCU_LINKER_SCRIPT} -nostartfiles --specs=nano.specs
                      -Wl,--gc-sections -Wl,-Map=$<TARGET_FILE_DIR:${target}>/${target}.map)
  set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS ${LANDLOC_MCU_LINKER_SCRIPT})
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DNM=arm-none-eabi-nm -DSIZE=arm-none-eabi-size -DIMAGE=$<TARGET_FILE:${target}>
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.cmake
    VERBATIM)
endfunction()

function(landloc_mcu_program name)
  cmake_parse_arguments(P "" "GENERATOR;INPUT;HEADER;GENERATOR_SOURCES" "SOURCES" ${ARGN})
  list(TRANSFORM P_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
  set(gen_extra "")
  if(P_GENERATOR_SOURCES)  # a landloc host library the generator needs, e.g. io (the log reader)
    file(GLOB gen_extra ${LANDLOC_ROOT}/${P_GENERATOR_SOURCES}/*.cpp)
  endif()
  if(P_GENERATOR)
    if(NOT EXISTS ${P_INPUT})
      message(STATUS "MCU program ${name} not built: ${P_INPUT} not found")
      return()
    endif()
    set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated/${name})
    get_filename_component(tool ${P_GENERATOR} NAME_WE)
    add_custom_command(OUTPUT ${gen_dir}/${tool}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}
      COMMAND ${LANDLOC_HOST_CXX} -std=c++20 -O2 -I${LANDLOC_ROOT} -o ${gen_dir}/${tool}
              ${CMAKE_CURRENT_SOURCE_DIR}/${P_GENERATOR} ${gen_extra}
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${P_GENERATOR} ${gen_extra} VERBATIM)
    add_custom_command(OUTPUT ${gen_dir}/${P_HEADER}
      COMMAND ${gen_dir}/${tool} ${P_INPUT} ${gen_dir}/${P_HEADER}
      DEPENDS ${gen_dir}/${tool} ${P_INPUT} VERBATIM)
    list(APPEND P_SOURCES ${gen_dir}/${P_HEADER})
  endif()
  landloc_mcu_image(${name} ${P_SOURCES})
  if(P_GENERATOR)
    target_include_directories(${name} PRIVATE ${gen_dir})
  endif()
endfunction()
include(${CMAKE_CURRENT_SOURCE_DIR}/programs.cmake)

# The instruction-count bench (mcu_bench.sh runs it under qemu with an exec trace).
landloc_mcu_image(mcu_bench bench/instruction_bench.cpp bench/bench_markers.cpp)
