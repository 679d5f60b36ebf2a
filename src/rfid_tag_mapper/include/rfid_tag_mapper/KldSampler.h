// KLD-sampling for static particle sets (Liu et al. Sect. V): draw particles by weight, skip particles that
// were drawn before (a static filter has no resampling, so a duplicate would count a hypothesis twice), count
// the occupied bins k and stop at n = chi2(k-1, 1-delta) / (2 eps) draws or n_max, keeping at least k_min.
//
// The draws are not made one by one: drawing with replacement and skipping duplicates picks new particles in
// exactly the order of weighted sampling without replacement (exponential keys E_i / w_i, smallest first),
// and the number of draws until the next new particle is geometric with success probability 1 - W_selected.
// This is the same random process as the literal loop, but it costs O(N) instead of O(n_max) when the
// weights are peaked (300000 duplicate draws per update otherwise).
#pragma once

#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "rfid_tag_mapper/SplitMix64.h"

namespace rfid_tag_mapper {

struct KldParams {
  bool enabled = true;
  double delta = 0.01;     // 1 - delta = probability that the KL error stays below epsilon
  double epsilon = 0.01;   // KL error bound
  double bin_size = 0.5;   // m, edge of the cubic bins that count the support
  int k_min = 1000;        // never keep fewer particles (if the set has them)
  int n_max = 300000;      // never draw more than this
  void validate() const;   // throws std::invalid_argument naming the parameter and its range
};

struct KldSelection {
  std::vector<int> indices;  // distinct particle indices, in the order they were drawn
  long long draws = 0;       // draws including the skipped duplicates
  int bins = 0;              // occupied bins among the selected particles
};

class KldSampler {
 public:
  explicit KldSampler(const KldParams& params);
  const KldParams& params() const { return params_; }

  // n_chi for k occupied bins (0 for k <= 1).
  double requiredDraws(int k);

  // weights: non-negative, any scale. bin_of(i): an integer key of particle i's bin.
  KldSelection select(const std::vector<double>& weights, const std::function<std::uint64_t(int)>& bin_of,
                      SplitMix64& rng);

  // Key of the bin holding (x, y, z) for this sampler's bin size.
  std::uint64_t binKey(double x, double y, double z) const;

 private:
  KldParams params_;
  double inv_bin_size_;
  std::vector<double> required_draws_;  // cache by k
};

}  // namespace rfid_tag_mapper
