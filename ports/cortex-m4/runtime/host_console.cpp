// SPDX-License-Identifier: MIT
// The host build of a test program: the console is stdout.
#include <cstdio>
#include <cstdlib>

#include "ports/cortex-m4/runtime/console.hpp"

namespace landloc::mcu {

void console_write(const char* text) { std::fputs(text, stdout); }

void exit_program(int status) {
  std::fflush(stdout);
  std::exit(status);
}

}  // namespace landloc::mcu

// Same entry as the MCU's reset handler takes (startup.cpp).
extern "C" int landloc_program_main();
int main() { landloc::mcu::exit_program(landloc_program_main()); }
