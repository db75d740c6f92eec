// SPDX-License-Identifier: MIT
// Ranging round and UWB power (paper §V-C: a round every 48 ms / 96 ms with 4 / 8 MDs; MD 342 mW
// average with 8 MDs, AD 150 mW while ranging; REFERENCE.md §1).
#pragma once

#include <span>

#include "eval/result.hpp"

namespace landloc::eval {

// Round period of one (AD, MD) pair: the median interval between its consecutive range
// arrivals t_0 < … < t_{n−1} (s) — the schedule's period; a lost exchange doubles one interval
// but is not a longer round. Fails on fewer than two arrivals, a non-finite time, or times not
// strictly increasing.
Result<double> round_period_s(std::span<const double> arrival_times_s);

// Mean power (W) = energy_j / duration_s. Fails unless energy is finite and >= 0 and the duration
// finite and > 0.
Result<double> mean_power_w(double energy_j, double duration_s);

}  // namespace landloc::eval
