// SPDX-License-Identifier: MIT
// The Loco deck's TWR outlier rule (REFERENCE.md §4, Bitcraze's lpsTwrTag): per anchor, a range
// is dropped when it lies 4 standard deviations or more from the mean of that anchor's last 32
// ranges. Every range enters the history, kept or not, and the history starts at zero, so the
// first ranges of an anchor are dropped until its history holds enough of them (as on the drone).
#pragma once

#include <cstdint>

namespace landloc::est {

class TwrOutlierFilter {
 public:
  static constexpr int kHistory = 32;
  static constexpr int kAnchors = 8;  // the Loco deck's TWR anchor ids 0–7
  static constexpr float kThresholdStd = 4.0f;

  // True: fuse it. Anchor ids beyond kAnchors have no history and always pass.
  bool accept(uint8_t anchor_id, float distance_m);
  void reset();

 private:
  float history_[kAnchors][kHistory] = {};
  uint8_t next_[kAnchors] = {};
};

}  // namespace landloc::est
