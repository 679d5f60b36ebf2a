// Systematic (low-variance) resampling: one uniform offset u0 ∈ [0, 1/N) and N equally spaced pointers
// u0 + i/N through the cumulative weights. Particle i gets floor(N·w_i) or ceil(N·w_i) copies, so the
// resampling adds the least possible variance, and costs O(N).
#pragma once

#include <vector>

namespace rfid_trajectory_pf {

class SystematicResampler {
 public:
  // `weights` normalized (sum 1), `offset` in [0, 1/N); writes N source indices, in ascending order.
  static void resample(const std::vector<double>& weights, double offset, std::vector<int>& sources);
};

}  // namespace rfid_trajectory_pf
