// SPDX-License-Identifier: MIT
#include "eval/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace landloc::eval {
namespace {

// Empty string when every value is finite, else the error message.
std::string check_values(std::span<const double> values) {
  if (values.empty()) return "empty list";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) return "non-finite value at index " + std::to_string(i);
  }
  return {};
}

}  // namespace

Result<MeanStd> mean_std(std::span<const double> values) {
  if (std::string error = check_values(values); !error.empty()) {
    return Result<MeanStd>::failure(std::move(error));
  }
  const double n = static_cast<double>(values.size());
  double sum = 0.0;
  for (const double v : values) sum += v;
  MeanStd out;
  out.n = values.size();
  out.mean = sum / n;
  if (values.size() > 1) {
    double squares = 0.0;
    for (const double v : values) squares += (v - out.mean) * (v - out.mean);
    out.std = std::sqrt(squares / (n - 1.0));
  }
  return Result<MeanStd>::success(out);
}

Result<double> trimmed_mean(std::span<const double> values, double trim_fraction) {
  if (std::string error = check_values(values); !error.empty()) {
    return Result<double>::failure(std::move(error));
  }
  if (!(trim_fraction >= 0.0 && trim_fraction < 0.5)) {
    return Result<double>::failure("trim fraction must be in [0, 0.5)");
  }
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  // The epsilon keeps e.g. 0.29 · 100 = 28.999999999999996 from trimming 28 instead of 29.
  // The min keeps at least one value for a fraction just below 0.5.
  const auto k = std::min(static_cast<std::size_t>(std::floor(
                              trim_fraction * static_cast<double>(sorted.size()) + 1e-9)),
                          (sorted.size() - 1) / 2);
  double sum = 0.0;
  for (std::size_t i = k; i < sorted.size() - k; ++i) sum += sorted[i];
  return Result<double>::success(sum / static_cast<double>(sorted.size() - 2 * k));
}

}  // namespace landloc::eval
