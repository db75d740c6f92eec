# SPDX-License-Identifier: MIT
# Emulated-MCU tests, include()d by tests/CMakeLists.txt in the host build. Each program of
# programs.cmake is built here for the host and, by the test core_cross_compiles_for_cortex_m4
# (check_build.sh → ports/cortex-m4/CMakeLists.txt), for the STM32F405 into <build>/cortex-m4;
# its test mcu_<name> runs both and compares them (run_mcu_test.sh). The cross build happens in
# ctest, so a missing cross compiler never breaks this configure: the tests are then skipped
# with a notice. All tests carry the label `mcu`: `ctest -L mcu`.
set(LANDLOC_MCU_DIR ${PROJECT_SOURCE_DIR}/ports/cortex-m4)
set(LANDLOC_MCU_IMAGE_DIR ${CMAKE_BINARY_DIR}/cortex-m4)

# The cross build is the fixture every MCU test needs; it gets the same shared data folder.
set_tests_properties(core_cross_compiles_for_cortex_m4 PROPERTIES
  FIXTURES_SETUP landloc_mcu_images ENVIRONMENT "LANDLOC_SHARED_DATA=${LANDLOC_SHARED_DATA}")

add_executable(landloc_mcu_compare ${LANDLOC_MCU_DIR}/tools/compare_outputs.cpp)
add_library(landloc_mcu_host_runtime STATIC ${LANDLOC_MCU_DIR}/runtime/report.cpp ${LANDLOC_MCU_DIR}/runtime/host_console.cpp)
target_link_libraries(landloc_mcu_host_runtime PUBLIC landloc_core)
set_target_properties(landloc_mcu_host_runtime PROPERTIES CXX_STANDARD 17)

function(landloc_mcu_program name)
  cmake_parse_arguments(P "" "GENERATOR;INPUT;HEADER;GENERATOR_SOURCES" "SOURCES" ${ARGN})
  set(test_args $<TARGET_FILE:landloc_mcu_compare>)
  set(host_exe landloc_mcu_${name}_host)
  if(P_GENERATOR AND NOT EXISTS ${P_INPUT})
    list(APPEND test_args "${P_INPUT} not found (CMake option LANDLOC_SHARED_DATA)")
    set(host_exe landloc_mcu_compare)  # not run: the test only prints the notice
  else()
    list(TRANSFORM P_SOURCES PREPEND ${LANDLOC_MCU_DIR}/)
    add_executable(${host_exe} ${P_SOURCES})
    target_link_libraries(${host_exe} PRIVATE landloc_mcu_host_runtime)
    set_target_properties(${host_exe} PROPERTIES CXX_STANDARD 17)
    if(P_GENERATOR)
      set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/mcu_generated/${name})
      add_executable(landloc_mcu_${name}_gen ${LANDLOC_MCU_DIR}/${P_GENERATOR})
      target_include_directories(landloc_mcu_${name}_gen PRIVATE ${PROJECT_SOURCE_DIR})
      if(P_GENERATOR_SOURCES)
        target_link_libraries(landloc_mcu_${name}_gen PRIVATE landloc_${P_GENERATOR_SOURCES})
      endif()
      add_custom_command(OUTPUT ${gen_dir}/${P_HEADER}
        COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}
        COMMAND landloc_mcu_${name}_gen ${P_INPUT} ${gen_dir}/${P_HEADER}
        DEPENDS landloc_mcu_${name}_gen ${P_INPUT} VERBATIM)
      target_sources(${host_exe} PRIVATE ${gen_dir}/${P_HEADER})
      target_include_directories(${host_exe} PRIVATE ${gen_dir})
    endif()
  endif()
  add_test(NAME mcu_${name}
           COMMAND ${LANDLOC_MCU_DIR}/run_mcu_test.sh $<TARGET_FILE:${host_exe}> ${LANDLOC_MCU_IMAGE_DIR}/${name}.elf ${test_args})
  set_tests_properties(mcu_${name} PROPERTIES LABELS mcu SKIP_RETURN_CODE 77 TIMEOUT 60
                       FIXTURES_REQUIRED landloc_mcu_images)
endfunction()
include(${LANDLOC_MCU_DIR}/programs.cmake)

# No function of the filter (core/estimation/ekf) with a stack frame over 512 B on the Cortex-M4
# (-fstack-usage of the cross build above).
add_test(NAME mcu_filter_stack_frames COMMAND ${LANDLOC_MCU_DIR}/check_stack_frames.sh ${LANDLOC_MCU_IMAGE_DIR} 512)
set_tests_properties(mcu_filter_stack_frames PROPERTIES LABELS mcu SKIP_RETURN_CODE 77 TIMEOUT 60
                     FIXTURES_REQUIRED landloc_mcu_images)
