// Learning the antenna model (Liu, Koch & Zell Sect. IV, the semi-autonomous scheme of Vorst & Zell):
// every reference tag, transformed into the antenna's frame at an inventory, is one observation of its grid
// cell: a detection (n+, with the RSS of the read) or a non-detection (n-). learn() turns the counts into
// p(d | cell) and, for the combined model, the RSS mean and standard deviation per cell.
//
// Sparse cells. A cell seen a few times has a noisy rate (1 observation gives p = 0 or 1) and a cell never
// seen has none, but the tag mapper multiplies thousands of these numbers. learn() therefore shrinks every
// cell towards its neighbourhood (empirical Bayes with a Beta prior):
//   p(d | c) = (n+_c + m * p_N) / (n_c + m),   p_N = sum n+ / sum n over the 3x3x3 (2D: 3x3) block around c
// with m = prior_strength pseudo-observations. Cells with many observations keep their own rate; sparse
// cells borrow from their neighbours, which the antenna's smooth radiation pattern justifies; a cell whose
// whole neighbourhood is unobserved gets p = 0 (nothing was ever detected there, so the model invents no
// range), and the lookup's floor keeps every likelihood above zero. The RSS mean and variance are shrunk
// the same way (strength rss_prior_strength) towards the neighbourhood's pooled detections, or towards the
// global RSS statistics when the neighbourhood has fewer than 2 detections, and sigma >= min_rss_std.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "rfid_sensor_model/AntennaModel.h"
#include "rfid_sensor_model/AntennaModelFile.h"

namespace rfid_sensor_model {

struct AntennaModelLearnerParams {
  ModelDims dims = ModelDims::k3D;
  ModelType type = ModelType::kCombined;
  // 3D default: x [-2, 8], y [-4, 4], z [-2, 2] m in 0.25 m cells (the Speedway reads up to ~8 m). For a
  // 2D model cells.z must be 1; like its lookup, its learning ignores z (all tag heights pooled).
  AntennaGrid grid;
  // Chosen by held-out log-likelihood (README "Sparse cells"): m = 0 / 2 / 50 / 300 scored -0.213 / -0.171 /
  // -0.160 / -0.160 per observation on a test route the model was not learned from.
  double prior_strength = 50.0;      // m, pseudo-observations of the neighbourhood prior, >= 0
  double rss_prior_strength = 30.0;  // pseudo-detections of the RSS prior, >= 0
  double min_rss_std = 1.0;          // dB, > 0: the reader quantizes RSS, so sigma below ~1 dB is noise
  double floor_probability = AntennaModel::kDefaultFloorProbability;

  // The 2D default: same x/y as the 3D grid, cells.z = 1 (every tag height pooled: the papers' 2D baseline).
  static AntennaModelLearnerParams defaults2D();
  // Throws std::invalid_argument naming the parameter and its allowed range.
  void validate() const;
};

class AntennaModelLearner {
 public:
  explicit AntennaModelLearner(const AntennaModelLearnerParams& params);

  // One observation of a tag at `tag_in_antenna` (antenna frame, m). rssi (dBm) is used only if detected
  // and finite. Returns false (and counts nothing) if the tag lies outside the grid.
  bool add(const Eigen::Vector3d& tag_in_antenna, bool detected, double rssi);
  // An extra RSS sample for an already counted detection (a tag read several times in one round).
  void addRssSample(const Eigen::Vector3d& tag_in_antenna, double rssi);

  long long observations() const { return observations_; }
  long long detections() const { return detections_; }
  long long outsideGrid() const { return outside_; }
  AntennaModelCounts counts() const;

  // Throws std::runtime_error if there are no observations, or (combined model) no RSS sample at all.
  AntennaModel learn(AntennaModelInfo info = {}) const;

  const AntennaModelLearnerParams& params() const { return params_; }

 private:
  AntennaModelLearnerParams params_;
  AntennaModel index_;  // an all-zero model of the same grid: its cellIndex() is the one lookup uses
  std::vector<long long> n_plus_, n_total_;
  std::vector<double> rss_count_, rss_sum_, rss_sum_sq_;
  long long observations_ = 0, detections_ = 0, outside_ = 0;
};

}  // namespace rfid_sensor_model
