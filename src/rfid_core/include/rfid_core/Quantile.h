// The project's one quantile rule: linear interpolation between order statistics (Hyndman & Fan type 7,
// numpy's and R's default), so that the simulator's read statistics, the estimators' error tables and the
// floor calibration report the same number for the same sample. Header-only: a few lines, used in hot
// loops of the statistics code.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace rfid_core {

// Quantile q in [0, 1] of an ascending sample; NaN for an empty one.
inline double quantileOfSorted(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double rank = q * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (rank - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

// The same for a sample in any order (sorted here, a copy).
inline double quantile(std::vector<double> sample, double q) {
  std::sort(sample.begin(), sample.end());
  return quantileOfSorted(sample, q);
}

}  // namespace rfid_core
