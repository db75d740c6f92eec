// SPDX-License-Identifier: MIT
// DW1000 frame timing (REFERENCE.md §3, DW1000 User Manual): preamble and SFD symbols, then the
// PHR, then data with Reed-Solomon parity (48 bits per 330 data bits). The RMARKER, the instant
// that timestamps refer to, is the start of the PHR.
#pragma once

#include <cstdint>

#include "sim/sim_time.hpp"

namespace landloc::sim {

enum class DataRate : uint8_t { Kbps110, Kbps850, Mbps6_8 };
enum class Prf : uint8_t { Mhz16, Mhz64 };

struct PhyConfig {
  // USL defaults (REFERENCE.md §2): channel 2, PRF 64 MHz, preamble 128, 6.8 Mb/s; SFD 8 symbols.
  Prf prf = Prf::Mhz64;
  DataRate data_rate = DataRate::Mbps6_8;
  uint16_t preamble_symbols = 128;
  uint16_t sfd_symbols = 8;
};

struct FrameTiming {
  SimTime preamble_and_sfd = 0;  // start of frame → RMARKER
  SimTime phr_and_data = 0;      // RMARKER → end of frame
  SimTime total() const { return preamble_and_sfd + phr_and_data; }
};

// Timing of a frame of `bytes_with_fcs` bytes (header + payload + 2-byte FCS).
FrameTiming frame_timing(const PhyConfig& phy, uint32_t bytes_with_fcs);
// Duration of one preamble symbol.
SimTime preamble_symbol(const PhyConfig& phy);

}  // namespace landloc::sim
