// How well an antenna model predicts held-out observations: the mean log-likelihood per observation of
// detections (log p(d | cell), and for a combined model log p(s | d, cell) p(d | cell)) and non-detections
// (log(1 - p(d | cell))), and the Brier score of p(d). Used to choose the sparse-cell prior and the cell
// size on data the model was not learned from (higher log-likelihood, lower Brier score is better).
#pragma once

#include <Eigen/Core>

#include "rfid_sensor_model/AntennaModel.h"

namespace rfid_sensor_model {

class AntennaModelScore {
 public:
  explicit AntennaModelScore(const AntennaModel& model) : model_(model) {}

  void add(const Eigen::Vector3d& tag_in_antenna, bool detected, double rssi);

  long long observations() const { return n_; }
  long long detections() const { return n_detected_; }
  long long outsideGrid() const { return n_outside_; }
  // Mean log p(d) / log(1 - p(d)) over all observations (the detection part of the likelihood).
  double meanDetectionLogLikelihood() const { return n_ > 0 ? sum_detection_ll_ / n_ : 0.0; }
  // Mean log p(s | d) p(d) over detections with a finite RSS (combined model; else the same as p(d)).
  double meanCombinedLogLikelihoodOfDetections() const {
    return n_rss_ > 0 ? sum_combined_ll_ / n_rss_ : 0.0;
  }
  double brierScore() const { return n_ > 0 ? sum_brier_ / n_ : 0.0; }

 private:
  const AntennaModel& model_;
  long long n_ = 0, n_detected_ = 0, n_outside_ = 0, n_rss_ = 0;
  double sum_detection_ll_ = 0.0, sum_combined_ll_ = 0.0, sum_brier_ = 0.0;
};

}  // namespace rfid_sensor_model
