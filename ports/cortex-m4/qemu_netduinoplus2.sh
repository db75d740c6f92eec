# SPDX-License-Identifier: MIT
# Sourced by run_mcu_test.sh and mcu_bench.sh: how an image runs on qemu's netduinoplus2
# (STM32F405, Cortex-M4F at 168 MHz). Semihosting output goes to a file, qemu's own messages
# to stderr; the program's SYS_EXIT_EXTENDED status becomes qemu's exit status.
#   landloc_qemu_run <image.elf> <console.txt> [extra qemu options...]
landloc_qemu_run() {
  local image=$1 console=$2
  shift 2
  timeout 120 qemu-system-arm -M netduinoplus2 -nographic -monitor none -serial null \
    -semihosting-config enable=on,target=native,chardev=landloc_console \
    -chardev file,id=landloc_console,path="$console" "$@" -kernel "$image"
}
