// SPDX-License-Identifier: MIT
// Bare-metal start for the STM32F405 (Cortex-M4F): vector table, reset handler, fault handlers.
// The core loads SP from word 0 and jumps to word 1 (qemu's netduinoplus2 maps flash at 0 too).
#include <cstdint>

#include "ports/cortex-m4/runtime/console.hpp"

extern "C" {
// Linker script symbols (stm32f405.ld). The stack top is declared as a function so that the
// vector table holds it without a cast and stays a constant (no dynamic initialisation).
void landloc_stack_top();
extern uint32_t landloc_data_start, landloc_data_end, landloc_data_load;
extern uint32_t landloc_bss_start, landloc_bss_end;
extern void (*landloc_init_array_start[])();
extern void (*landloc_init_array_end[])();

int landloc_program_main();
[[noreturn]] void landloc_start();
[[noreturn]] void landloc_reset_handler();
[[noreturn]] void landloc_fault_handler();
}

// Enables the FPU before anything else runs: with -mfloat-abi=hard the compiler may use the FP
// registers in any function, and touching them with CP10/CP11 disabled is a UsageFault. Written
// in assembly so that no compiled code can run first.
extern "C" __attribute__((naked, noreturn)) void landloc_reset_handler() {
  asm volatile(
      "ldr r0, =0xE000ED88\n"      // SCB->CPACR
      "ldr r1, [r0]\n"
      "orr r1, r1, #0x00F00000\n"  // CP10 and CP11: full access
      "str r1, [r0]\n"
      "dsb\n"
      "isb\n"
      "b landloc_start\n");
}

extern "C" void landloc_start() {
  const uint32_t* src = &landloc_data_load;
  for (uint32_t* dst = &landloc_data_start; dst < &landloc_data_end;) *dst++ = *src++;
  for (uint32_t* dst = &landloc_bss_start; dst < &landloc_bss_end;) *dst++ = 0;
  // Test programs may have static constructors; core/ must not need them: the Crazyflie firmware
  // never runs .init_array (the size table and the symbol check show it has none).
  for (void (**ctor)() = landloc_init_array_start; ctor < landloc_init_array_end; ++ctor) (*ctor)();
  landloc::mcu::exit_program(landloc_program_main());
}

// Any fault ends the program with status 3 instead of hanging qemu until the test's timeout.
extern "C" void landloc_fault_handler() {
  landloc::mcu::console_write("FAULT: CPU exception (HardFault, MemManage, BusFault, UsageFault or NMI)\n");
  landloc::mcu::exit_program(3);
}

namespace {
using Vector = void (*)();
constexpr int kCoreVectorCount = 16;  // SP, reset, 14 system exceptions; no IRQ is ever enabled
}  // namespace

extern "C" __attribute__((section(".isr_vector"), used)) const Vector landloc_vector_table[kCoreVectorCount] = {
    landloc_stack_top,
    landloc_reset_handler,
    landloc_fault_handler,  // NMI
    landloc_fault_handler,  // HardFault
    landloc_fault_handler,  // MemManage
    landloc_fault_handler,  // BusFault
    landloc_fault_handler,  // UsageFault
    nullptr, nullptr, nullptr, nullptr,
    landloc_fault_handler,  // SVCall
    landloc_fault_handler,  // DebugMonitor
    nullptr,
    landloc_fault_handler,  // PendSV
    landloc_fault_handler,  // SysTick (never enabled)
};
