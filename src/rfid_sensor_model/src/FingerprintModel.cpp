#include "rfid_sensor_model/FingerprintModel.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rfid_sensor_model {

FingerprintModel::FingerprintModel(int k_max, double distance_step, int distance_bins,
                                   std::vector<double> table, FingerprintModelInfo info)
    : k_max_(k_max),
      distance_step_(distance_step),
      distance_bins_(distance_bins),
      table_(std::move(table)),
      info_(std::move(info)) {
  if (k_max_ < 0 || k_max_ > 100000) {
    throw std::invalid_argument("FingerprintModel: k_max must be in [0, 100000], got " +
                                std::to_string(k_max_));
  }
  if (!(distance_step_ > 0.0) || !std::isfinite(distance_step_)) {
    throw std::invalid_argument("FingerprintModel: distance_step must be finite and > 0, got " +
                                std::to_string(distance_step_));
  }
  if (distance_bins_ < 2 || distance_bins_ > 10000000) {
    throw std::invalid_argument("FingerprintModel: distance_bins must be in [2, 1e7], got " +
                                std::to_string(distance_bins_));
  }
  const std::size_t expected = static_cast<std::size_t>(k_max_ + 1) * distance_bins_;
  if (table_.size() != expected) {
    throw std::invalid_argument("FingerprintModel: table has " + std::to_string(table_.size()) +
                                " values, (k_max + 1) * distance_bins = " + std::to_string(expected));
  }
  for (std::size_t i = 0; i < table_.size(); ++i) {
    if (!std::isfinite(table_[i]) || table_[i] < 0.0) {
      throw std::invalid_argument("FingerprintModel: table value " + std::to_string(i) + " (k = " +
                                  std::to_string(i / distance_bins_) + ", bin " +
                                  std::to_string(i % distance_bins_) +
                                  ") must be finite and >= 0, got " + std::to_string(table_[i]));
    }
  }
  inv_distance_step_ = 1.0 / distance_step_;
}

double FingerprintModel::likelihood(int k, double d) const {
  if (table_.empty()) return kLikelihoodFloor;
  k = std::clamp(k, 0, k_max_);
  const double* row = table_.data() + static_cast<std::size_t>(k) * distance_bins_;
  const double f = d * inv_distance_step_;
  double value;
  if (!(f > 0.0)) {  // also NaN: a distance that is not a number cannot be interpolated
    value = row[0];
  } else if (f >= distance_bins_ - 1) {
    value = row[distance_bins_ - 1];
  } else {
    const int i = static_cast<int>(f);
    const double t = f - i;
    value = row[i] + t * (row[i + 1] - row[i]);
  }
  return std::max(value, kLikelihoodFloor);
}

int FingerprintModel::jaccardRow(int shared, int size_a, int size_b, int bins) {
  const int uni = size_a + size_b - shared;
  if (shared <= 0 || uni <= 0 || bins <= 0) return 0;
  // Integer arithmetic: ceil(shared * bins / uni) without rounding surprises at the bin edges.
  const long long row = (static_cast<long long>(shared) * bins + uni - 1) / uni;
  return static_cast<int>(std::min<long long>(row, bins));
}

}  // namespace rfid_sensor_model
