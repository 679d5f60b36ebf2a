// Systematic (low-variance) resampling: one uniform offset u0 ∈ [0, 1/N) and N equally spaced pointers
// u0 + i/N through the cumulative weights. Particle i gets floor(N·w_i) or ceil(N·w_i) copies, so the
// resampling adds the least possible variance, and costs O(N).
#pragma once

#include <vector>

namespace rfid_core {

class SystematicResampler {
 public:
  // `weights` normalized (sum 1), `offset` in [0, 1/N); writes N source indices, in ascending order.
  static void resample(const std::vector<double>& weights, double offset, std::vector<int>& sources);
  // The same with `count` pointers (offset in [0, 1/count)): a cloud thinned or grown while resampled.
  static void resample(const std::vector<double>& weights, double offset, std::vector<int>& sources, int count);
};

// Kish's effective sample size 1 / Σ w_i² of normalized weights (N for uniform weights, 1 for one particle
// holding all); 0 for an empty or all-zero set.
inline double effectiveSampleSize(const std::vector<double>& weights) {
  double sum_sq = 0.0;
  for (const double w : weights) sum_sq += w * w;
  return sum_sq > 0.0 ? 1.0 / sum_sq : 0.0;
}

}  // namespace rfid_core
