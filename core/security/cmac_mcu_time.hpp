// SPDX-License-Identifier: MIT
// How long one AES-CMAC seal or verification of a frame keeps the Crazyflie's MCU (STM32F405,
// Cortex-M4 at 168 MHz) busy: what a schedule that seals a frame between fixing its content and
// transmitting it must leave room for (core/swarm/beacon/beacon_schedule.hpp).
// Measured (bench/results.json → mcu_instructions, instructions counted under qemu) with the
// byte-wise AES this budget was sized on: sealing a 1-block coordinate poll 4 521, a 3-block 4-AD
// beacon 12 949; verifying and decoding that beacon 13 676: ≈ 4 214 per AES block and ≈ 300
// besides. The budget takes 4 300 per block and 1 000 besides. Since the T-table AES
// (aes128.cpp, 2026-12-22) the same frames take 1 249 / 3 133 / 3 860 (≈ 940 per block): the
// budget is kept, 4× above the count, until a cycle count on the drone replaces both factors
// (the schedules built on it, beacon_schedule.hpp, stay as they were measured in the simulator).
// qemu counts instructions, not cycles: the Cortex-M4 needs ≥ 1 cycle each, 2 for a load, 2–4
// for a taken branch, and the flash's 5 wait states at 168 MHz show on data reads the ART
// accelerator misses (the S-box). The budget takes 1.5 cycles per instruction; DWT CYCCNT on the
// drone should replace that factor with a measurement.
#pragma once

#include <cstddef>
#include <cstdint>

namespace landloc::security {

inline constexpr uint32_t kCmacBlockInstructions = 4300;
inline constexpr uint32_t kCmacFixedInstructions = 1000;
inline constexpr uint32_t kMcuClockMhz = 168;
inline constexpr uint32_t kCyclesPerInstructionX2 = 3;  // 1.5 cycles per instruction

// AES blocks of a CMAC over `bytes` (an empty message is one padded block, RFC 4493).
constexpr uint32_t cmac_blocks(size_t bytes) { return bytes == 0 ? 1u : static_cast<uint32_t>((bytes + 15) / 16); }
constexpr uint32_t cmac_budget_instructions(size_t signed_bytes) {
  return kCmacFixedInstructions + kCmacBlockInstructions * cmac_blocks(signed_bytes);
}
// The MCU time (µs, rounded up) of sealing or verifying a frame whose signed part (header,
// payload, epoch and counter: core/uwb/frame_auth.hpp) has `signed_bytes` bytes.
constexpr uint32_t cmac_mcu_us(size_t signed_bytes) {
  const uint32_t cycles = cmac_budget_instructions(signed_bytes) * kCyclesPerInstructionX2 / 2;
  return (cycles + kMcuClockMhz - 1) / kMcuClockMhz;
}

}  // namespace landloc::security
