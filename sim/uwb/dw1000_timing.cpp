// SPDX-License-Identifier: MIT
#include "sim/uwb/dw1000_timing.hpp"

namespace landloc::sim {
namespace {

// Symbol durations in picoseconds (REFERENCE.md §3; DW1000 User Manual §9).
constexpr double kPreambleSymbolPs[2] = {993'590.0, 1'017'630.0};    // PRF 16, 64 MHz
constexpr double kPhrSymbolPs[3] = {8'205'130.0, 1'025'640.0, 1'025'640.0};  // 110k; 850k and 6.8M send the PHR at 850 kb/s
constexpr double kDataBitPs[3] = {8'205'130.0, 1'025'640.0, 128'210.0};
constexpr int kPhrBits = 21;  // PHR symbols in the airtime formula of REFERENCE.md §3

}  // namespace

SimTime preamble_symbol(const PhyConfig& phy) {
  return static_cast<SimTime>(kPreambleSymbolPs[static_cast<int>(phy.prf)]);
}

FrameTiming frame_timing(const PhyConfig& phy, uint32_t bytes_with_fcs) {
  const int rate = static_cast<int>(phy.data_rate);
  const double bits = 8.0 * bytes_with_fcs;
  const double rs_blocks = static_cast<double>((8 * bytes_with_fcs + 329) / 330);  // ⌈8B/330⌉
  FrameTiming t;
  t.preamble_and_sfd = static_cast<SimTime>((phy.preamble_symbols + phy.sfd_symbols) * kPreambleSymbolPs[static_cast<int>(phy.prf)]);
  t.phr_and_data = static_cast<SimTime>(kPhrBits * kPhrSymbolPs[rate] + (bits + 48.0 * rs_blocks) * kDataBitPs[rate]);
  return t;
}

}  // namespace landloc::sim
