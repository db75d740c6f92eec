// SPDX-License-Identifier: MIT
#include "sim/uwb/device_clock.hpp"

#include <cmath>

#include "core/uwb/device_time.hpp"

namespace landloc::sim {
namespace {
// 63.8976 GHz = 638976 ticks per 10^7 ps.
constexpr int64_t kTickNum = 638976;
constexpr int64_t kTickDen = 10'000'000;
constexpr int64_t kTickNumReduced = 4992, kTickDenReduced = 78125;  // over gcd 128
static_assert(kTickNum * kTickDenReduced == kTickDen * kTickNumReduced);
}  // namespace

void DeviceClock::split(SimTime t, int64_t* whole, double* frac) const {
  // t · 638976 / 10^7 = t · 4992 / 78125 (the common factor 128 out). Split t = q · 78125 + r so
  // that only r · 4992 (< 3.9e8) is multiplied: the same quotient and remainder as the 128-bit
  // product (whose division was a libgcc call, 1 % of a mission), for either sign of t.
  const int64_t q = t / kTickDenReduced, r = t % kTickDenReduced;
  const int64_t rn = r * kTickNumReduced;
  int64_t nominal = q * kTickNumReduced + rn / kTickDenReduced;
  double f = static_cast<double>(kTickNum / kTickNumReduced * (rn % kTickDenReduced)) / static_cast<double>(kTickDen);
  if (f < 0) {  // t < 0: keep frac in [0, 1)
    f += 1.0;
    --nominal;
  }
  f += (static_cast<double>(nominal) + f) * ppm_ * 1e-6;
  const double fl = std::floor(f);
  *whole = nominal + static_cast<int64_t>(fl);
  *frac = f - fl;
}

double DeviceClock::elapsed_ticks(SimTime t) const {
  int64_t w = 0;
  double f = 0.0;
  split(t, &w, &f);
  return static_cast<double>(w) + f;
}

uint64_t DeviceClock::ticks_floor(SimTime t) const {
  int64_t w = 0;
  double f = 0.0;
  split(t, &w, &f);
  return uwb::wrap40(start_ + static_cast<uint64_t>(w));
}

uint64_t DeviceClock::ticks_nearest(SimTime t) const {
  int64_t w = 0;
  double f = 0.0;
  split(t, &w, &f);
  return uwb::wrap40(start_ + static_cast<uint64_t>(w) + (f >= 0.5 ? 1 : 0));
}

SimTime DeviceClock::true_time_of(uint64_t ticks, SimTime near) const {
  int64_t w = 0;
  double f = 0.0;
  split(near, &w, &f);
  const int64_t delta = uwb::diff40(ticks, uwb::wrap40(start_ + static_cast<uint64_t>(w)));
  const double ps_per_tick = static_cast<double>(kTickDen) / static_cast<double>(kTickNum) / (1.0 + ppm_ * 1e-6);
  SimTime t = near + static_cast<SimTime>(std::ceil((static_cast<double>(delta) - f) * ps_per_tick));
  // Settle on the first picosecond whose floor reads `ticks` (the estimate is within a step).
  while (uwb::diff40(ticks_floor(t), ticks) < 0) ++t;
  while (uwb::diff40(ticks_floor(t - 1), ticks) >= 0) --t;
  return t;
}

}  // namespace landloc::sim
