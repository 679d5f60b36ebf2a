// Learning the fingerprint model of Vorst & Zell (Sect. V-B) from training fingerprints with true positions.
// Over all pairs (i, j): d = |x_i - x_j| (x/y), k = min(EQU(f_i, f_j), k_max).
//   p(Z = k)      by counting pairs;
//   p(d | Z = k)  Gaussian KDE of the pairs with EQU = k, bandwidth h_k = 1.06 sigma_k n_k^(-1/5);
//   p(d)          = sum_k p(Z = k) p(d | Z = k): the KDE of all pair distances with those same kernels.
//   p(Z = k | d)  = p(d | Z = k) p(Z = k) / p(d)   (Eq. 5), tabulated over d.
// The same KDE + Bayes tabulates p(J | d) for the Jaccard index J = k / (n_i + n_j - k) binned into
// jaccard_bins rows, over tag/antenna pairs and over tags alone (FingerprintModel::jaccard(), tagJaccard()):
// EQU grows with the number of tags a round holds, J much less so, which lets a model learned in one
// environment serve another with fewer or more tags per round.
// The paper estimates p(d) by a KDE of its own (one bandwidth for all pairs); that differs from the mixture
// by O(h^2) and would leave sum_k p(Z = k | d) != 1, which a likelihood used to compare particles must not.
// Speed: tag/antenna keys are inverted so that EQU is counted only for pairs sharing a key, and distances
// go into fine histograms before the KDE, so 8000 fingerprints (3.2e7 pairs) take seconds.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "rfid_sensor_model/Fingerprint.h"
#include "rfid_sensor_model/FingerprintModel.h"

namespace rfid_sensor_model {

struct FingerprintModelLearnerParams {
  int k_max = 20;                // rows 0..k_max, the last pools k >= k_max; in [1, 1000]
  double distance_step = 0.05;   // m, table resolution, in (0, 10]
  double max_distance = 0.0;     // m, table extent; 0 = the largest training pair distance
  double histogram_bin = 0.005;  // m, pair-distance histogram bin, in (0, distance_step]
  double bandwidth = 0.0;        // m; 0 = normal reference rule per k (the paper), > 0 = fixed for all k
  // Bins of the Jaccard tables learned with the EQU table (FingerprintModel::jaccard(), tagJaccard());
  // 0 = learn none (the model file then holds only the paper's EQU table); in [0, 1000].
  int jaccard_bins = 20;
  // Throws std::invalid_argument naming the parameter and its allowed range.
  void validate() const;
};

struct FingerprintModelLearning {
  FingerprintModel model;
  std::vector<double> prior;           // p(Z = k), k = 0..k_max
  std::vector<long long> pair_counts;  // pairs with k equal keys (k_max: >= k_max)
  std::vector<double> bandwidths;      // h_k used (0 where no pair had k)
  std::vector<double> evidence;        // p(d) at the table's distances
};

class FingerprintModelLearner {
 public:
  explicit FingerprintModelLearner(const FingerprintModelLearnerParams& params = {});

  // Adds a training fingerprint taken at `position` (map frame x/y, m). The keys are normalized here.
  void add(Fingerprint fingerprint, const Eigen::Vector2d& position);
  std::size_t size() const { return fingerprints_.size(); }
  const std::vector<Fingerprint>& fingerprints() const { return fingerprints_; }
  const std::vector<Eigen::Vector2d>& positions() const { return positions_; }

  // Throws std::runtime_error with fewer than 2 fingerprints or when all positions coincide.
  FingerprintModelLearning learn(FingerprintModelInfo info = {}) const;

 private:
  FingerprintModelLearnerParams params_;
  std::vector<Fingerprint> fingerprints_;
  std::vector<Eigen::Vector2d> positions_;
};

}  // namespace rfid_sensor_model
