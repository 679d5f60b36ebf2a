#include "rfid_sensor_model/AntennaModelScore.h"

#include <cmath>

namespace rfid_sensor_model {

void AntennaModelScore::add(const Eigen::Vector3d& tag_in_antenna, bool detected, double rssi) {
  const int cell = model_.cellIndex(tag_in_antenna);
  if (cell < 0) ++n_outside_;
  ++n_;
  const double p = model_.detectionProbability(cell);
  if (detected) {
    ++n_detected_;
    sum_detection_ll_ += std::log(p);
    if (std::isfinite(rssi)) {
      ++n_rss_;
      sum_combined_ll_ += std::log(model_.detectionLikelihood(cell, rssi));
    }
  } else {
    sum_detection_ll_ += std::log(model_.missLikelihood(cell));
  }
  const double outcome = detected ? 1.0 : 0.0;
  sum_brier_ += (p - outcome) * (p - outcome);
}

}  // namespace rfid_sensor_model
