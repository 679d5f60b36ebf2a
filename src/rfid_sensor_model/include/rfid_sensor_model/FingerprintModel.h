// The fingerprint similarity model of Vorst & Zell (Sect. V): p(Z = k | d), the probability that two
// fingerprints taken d metres apart share k tag/antenna pairs (EQU = k). Stored as a table over d for each
// k = 0 … k_max (k >= k_max pooled), so that the particle filter's lookup is O(1).
#pragma once

#include <memory>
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

// Odometry noise learned from the training run's odometry against its true poses (one step = one inventory
// round), in the form of the trajectory filter's motion model: heading std = rot_per_rot·|Δθ| +
// rot_per_trans·d, position std per axis = trans_per_trans·d + trans_per_rot·|Δθ|. known = false: the
// model file does not say (older files, or a training bag without odometry).
struct OdometryNoise {
  bool known = false;
  double rot_per_rot = 0.0;      // rad per rad turned
  double rot_per_trans = 0.0;    // rad per m driven
  double trans_per_trans = 0.0;  // m per m driven
  double trans_per_rot = 0.0;    // m per rad turned
  long long steps = 0;           // odometry increments the fit used
  int horizon_steps = 0;         // longest window of accumulated heading error in the fit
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

  // Optional models of similarities normalised by the two rounds' sizes, learned with the EQU table (older
  // files have none; then these return null). Each is a FingerprintModel of its own whose row r is the
  // Jaccard index J = shared / (n_a + n_b - shared) binned by jaccardRow():
  //   jaccard():     over tag/antenna pairs (as EQU);
  //   tagJaccard():  over tags, whichever antenna read them: it does not depend on the heading, so a
  //                  revisit at 90° to the earlier pass still compares.
  const std::shared_ptr<const FingerprintModel>& jaccard() const { return jaccard_; }
  const std::shared_ptr<const FingerprintModel>& tagJaccard() const { return tag_jaccard_; }
  void setJaccard(std::shared_ptr<const FingerprintModel> m) { jaccard_ = std::move(m); }
  void setTagJaccard(std::shared_ptr<const FingerprintModel> m) { tag_jaccard_ = std::move(m); }
  // Row of a Jaccard table with `bins` bins: 0 for J = 0, else ceil(J · bins) (J = 1 -> bins).
  static int jaccardRow(int shared, int size_a, int size_b, int bins);

  const OdometryNoise& odometryNoise() const { return odometry_noise_; }
  void setOdometryNoise(const OdometryNoise& noise) { odometry_noise_ = noise; }

 private:
  int k_max_ = 0;
  double distance_step_ = 0.1;
  double inv_distance_step_ = 10.0;
  int distance_bins_ = 0;
  std::vector<double> table_;
  FingerprintModelInfo info_;
  std::shared_ptr<const FingerprintModel> jaccard_, tag_jaccard_;
  OdometryNoise odometry_noise_;
};

}  // namespace rfid_sensor_model
