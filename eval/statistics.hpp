// SPDX-License-Identifier: MIT
// Statistics over repetitions and robust averages (paper §V-A: "Every experiment is repeated 5
// times, and we report the mean and standard deviation values"; §V-B: trimmed mean).
#pragma once

#include <cstddef>
#include <span>

#include "eval/result.hpp"

namespace landloc::eval {

struct MeanStd {
  double mean = 0.0;
  // Sample standard deviation, sqrt(Σ(x − mean)² / (n − 1)); 0 for a single value.
  double std = 0.0;
  std::size_t n = 0;
};

// Mean and sample std of `values`. Fails on an empty list or a non-finite value.
Result<MeanStd> mean_std(std::span<const double> values);

// Default trim of the shift vector: 10 % of the samples dropped at each end (paper §V-B does not
// state its trim; 10 % per side is the common choice and the brief's).
inline constexpr double kDefaultTrimFraction = 0.10;

// Trimmed mean: sort the n values, drop k = floor(trim_fraction · n) from each end, and average
// the n − 2k that remain. trim_fraction must be in [0, 0.5); 0 gives the plain mean. Fails on an
// empty list, a non-finite value or a trim fraction outside [0, 0.5).
Result<double> trimmed_mean(std::span<const double> values,
                            double trim_fraction = kDefaultTrimFraction);

}  // namespace landloc::eval
