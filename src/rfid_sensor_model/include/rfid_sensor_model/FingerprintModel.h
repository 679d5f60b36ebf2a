// The fingerprint similarity model of Vorst & Zell (Sect. V): p(Z = k | d), the probability that two
// fingerprints taken d metres apart share k tag/antenna pairs (EQU = k). Stored as a table over d for each
// k = 0 … k_max (k >= k_max pooled), so that the particle filter's lookup is O(1).
#pragma once

#include <string>
#include <vector>

namespace rfid_sensor_model {

struct FingerprintModelInfo {
  std::string source;
  std::string created;
  long long pairs = 0;      // training pairs counted
  double bandwidth = 0.0;   // KDE bandwidth used (m), or the mean over k
  // Mean number of tag/antenna pairs per training fingerprint; 0 = not known (older files). The model maps
  // absolute EQU to distances, so it only fits where rounds hold about as many pairs (the paper: training
  // tags "similar in density"); users of the model compare their rounds with this.
  double keys_per_round = 0.0;
};

class FingerprintModel {
 public:
  // Lower bound of likelihood(): a pair that shares more tags than the training data ever showed at that
  // distance must not zero a particle.
  static constexpr double kLikelihoodFloor = 1e-9;

  FingerprintModel() = default;
  // table: (k_max + 1) rows of distance_bins values, row k = p(Z = k | d) at d = i * distance_step.
  // Throws std::invalid_argument on wrong sizes, negative or non-finite values.
  FingerprintModel(int k_max, double distance_step, int distance_bins, std::vector<double> table,
                   FingerprintModelInfo info = {});

  int kMax() const { return k_max_; }
  double distanceStep() const { return distance_step_; }
  int distanceBins() const { return distance_bins_; }
  double maxDistance() const { return distance_step_ * (distance_bins_ - 1); }
  const FingerprintModelInfo& info() const { return info_; }
  const std::vector<double>& table() const { return table_; }

  // p(Z = k | d), k clipped to k_max, d clipped to the table; linear interpolation; never exactly zero.
  double likelihood(int k, double d) const;

 private:
  int k_max_ = 0;
  double distance_step_ = 0.1;
  double inv_distance_step_ = 10.0;
  int distance_bins_ = 0;
  std::vector<double> table_;
  FingerprintModelInfo info_;
};

}  // namespace rfid_sensor_model
