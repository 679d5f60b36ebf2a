#include "rfid_sim_reader/ShadowingField.h"

#include "rfid_sim_reader/Random.h"

#include <cmath>

namespace rfid_sim_reader {

ShadowingField::ShadowingField(double sigma_db, double correlation_length_m, int components,
                               double angle_correlation_rad)
    : sigma_(sigma_db),
      length_(correlation_length_m),
      components_(components),
      angle_length_(angle_correlation_rad),
      amplitude_(sigma_db * std::sqrt(2.0 / components)) {}

std::size_t ShadowingField::addTag(std::uint64_t seed) {
  Random rng(seed);
  for (int i = 0; i < components_; ++i) {
    Eigen::Vector4d w;
    w << rng.normal() / length_, rng.normal() / length_, rng.normal() / length_, rng.uniform(0.0, 2.0 * M_PI);
    waves_.push_back(w);
  }
  // Drawn after the position waves, so that a field without direction dependence is unchanged.
  if (angle_length_ > 0.0)
    for (int i = 0; i < components_; ++i)
      direction_waves_.emplace_back(rng.normal() / angle_length_, rng.normal() / angle_length_, rng.normal() / angle_length_);
  return waves_.size() / components_ - 1;
}

double ShadowingField::valueDb(std::size_t tag, const Eigen::Vector3d& p, const Eigen::Vector3d& b) const {
  if (sigma_ <= 0.0) return 0.0;
  double sum = 0.0;
  const Eigen::Vector4d* w = &waves_[tag * components_];
  const Eigen::Vector3d* u = angle_length_ > 0.0 ? &direction_waves_[tag * components_] : nullptr;
  for (int i = 0; i < components_; ++i)
    sum += std::cos(w[i].x() * p.x() + w[i].y() * p.y() + w[i].z() * p.z() + w[i].w() + (u ? u[i].dot(b) : 0.0));
  return amplitude_ * sum;
}

}  // namespace rfid_sim_reader
