# SPDX-License-Identifier: MIT
# Debian's gcc-arm-none-eabi + libstdc++-arm-none-eabi-newlib for the STM32F405 (Cortex-M4F).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(LANDLOC_MCU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard -fno-exceptions -fno-rtti -Os -ffunction-sections -fdata-sections")
set(CMAKE_C_FLAGS_INIT "${LANDLOC_MCU_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT "${LANDLOC_MCU_FLAGS} -fno-threadsafe-statics")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
