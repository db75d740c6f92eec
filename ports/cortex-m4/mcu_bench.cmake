# SPDX-License-Identifier: MIT
# MCU instruction counts, include()d by bench/CMakeLists.txt. The writer is a host program; the
# target landloc_mcu_bench runs mcu_bench.sh (cross build + qemu trace) and updates
# bench/results.json:   cmake --build <build> --target landloc_mcu_bench
add_executable(landloc_mcu_bench_results ${PROJECT_SOURCE_DIR}/ports/cortex-m4/tools/write_mcu_results.cpp)
target_link_libraries(landloc_mcu_bench_results PRIVATE landloc_bench_results)
add_custom_target(landloc_mcu_bench
  COMMAND ${PROJECT_SOURCE_DIR}/ports/cortex-m4/mcu_bench.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}/bench/results.json
  DEPENDS landloc_mcu_bench_results
  USES_TERMINAL VERBATIM)
