# SPDX-License-Identifier: MIT
# Bare-metal build of core/ for the Crazyflie's STM32F405:
#   cmake -S ports/cortex-m4 -B build/cortex-m4 -DCMAKE_TOOLCHAIN_FILE=ports/cortex-m4/toolchain-cortex-m4.cmake
# Builds core/ as a static library and fails if it references heap allocation or exceptions.
cmake_minimum_required(VERSION 3.25)
project(landloc_cortex_m4 LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

set(LANDLOC_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)
file(GLOB_RECURSE LANDLOC_CORE_SOURCES CONFIGURE_DEPENDS ${LANDLOC_ROOT}/core/*.cpp)
add_library(landloc_core_m4 STATIC ${LANDLOC_CORE_SOURCES})
target_include_directories(landloc_core_m4 PUBLIC ${LANDLOC_ROOT})
target_compile_options(landloc_core_m4 PRIVATE -Wall -Wextra -Werror -Wdouble-promotion)

# The firmware rules, checked on what the compiler really emitted.
add_custom_command(TARGET landloc_core_m4 POST_BUILD
  COMMAND ${CMAKE_COMMAND} -DNM=arm-none-eabi-nm -DSIZE=arm-none-eabi-size -DLIB=$<TARGET_FILE:landloc_core_m4>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.cmake
  VERBATIM)
