# SPDX-License-Identifier: MIT
# The programs that run on the STM32F405 (qemu netduinoplus2) and on the host, from the same
# source; ctest compares their outputs (mcu_tests.cmake). Included by both builds, which each
# define landloc_mcu_program(<name> SOURCES <files> [GENERATOR <tool.cpp> INPUT <file> HEADER <name.hpp>]):
#   SOURCES    relative to ports/cortex-m4; they define landloc_run_checks (runtime/report.hpp)
#   GENERATOR  host tool run at build time as `tool INPUT <build dir>/HEADER`; the sources include HEADER
# A program whose INPUT is missing is not built and its test is skipped with a notice.
# Adding one (e.g. the EKF on a recorded sensor snippet) is one call here and its source file.
landloc_mcu_program(frame_codec SOURCES programs/frame_codec_check.cpp)
landloc_mcu_program(ds_twr SOURCES programs/ds_twr_check.cpp
  GENERATOR programs/miluv_rows_gen.cpp INPUT ${LANDLOC_SHARED_DATA}/miluv/range_data.csv HEADER miluv_ds_twr_rows.hpp)
landloc_mcu_program(mds SOURCES programs/mds_check.cpp)
landloc_mcu_program(ekf_snippet SOURCES programs/ekf_snippet_check.cpp
  GENERATOR programs/log00_snippet_gen.cpp GENERATOR_SOURCES io
  INPUT ${LANDLOC_SHARED_DATA}/util/twr-static-0607-log00/log00 HEADER log00_snippet.hpp)
landloc_mcu_program(cmac SOURCES programs/cmac_check.cpp)
