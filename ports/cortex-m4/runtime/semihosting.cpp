// SPDX-License-Identifier: MIT
// Arm semihosting (Arm IHI 0066 / "Semihosting for AArch32 and AArch64"): on M-profile the call
// is `bkpt 0xAB` with the operation in r0 and its argument in r1. qemu implements it with
// `-semihosting-config enable=on,target=native`.
#include <cstdint>

#include "ports/cortex-m4/runtime/console.hpp"

namespace landloc::mcu {
namespace {

constexpr uint32_t kSysWrite0 = 0x04;        // r1 = NUL-terminated string
constexpr uint32_t kSysExitExtended = 0x20;  // r1 = {reason, subcode}: the subcode is the status
constexpr uint32_t kAdpStoppedApplicationExit = 0x20026;

uint32_t semihosting_call(uint32_t operation, const void* argument) {
  register uint32_t r0 asm("r0") = operation;
  register const void* r1 asm("r1") = argument;
  asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

}  // namespace

void console_write(const char* text) { semihosting_call(kSysWrite0, text); }

void exit_program(int status) {
  // SYS_EXIT on AArch32 carries no status (only "exited" or "failed"); SYS_EXIT_EXTENDED does.
  const uint32_t block[2] = {kAdpStoppedApplicationExit, static_cast<uint32_t>(status)};
  semihosting_call(kSysExitExtended, block);
  for (;;) {
    asm volatile("bkpt 0x00");  // no debugger host: stop here
  }
}

}  // namespace landloc::mcu
