// SPDX-License-Identifier: MIT
// What a test or bench program needs from its platform: text out and an exit status. Two
// implementations, one per build of the same program: semihosting.cpp (the STM32F405 under qemu
// or behind a debugger) and host_console.cpp (the host, stdout).
#pragma once

namespace landloc::mcu {

// Writes a NUL-terminated string to the console as it is (no newline added).
void console_write(const char* text);

// Ends the program with `status` as the process exit status (0 = success).
[[noreturn]] void exit_program(int status);

}  // namespace landloc::mcu
