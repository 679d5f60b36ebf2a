#include "rfid_sim_reader/ShadowingField.h"

#include "rfid_sim_reader/Random.h"

#include <cmath>

namespace rfid_sim_reader {

ShadowingField::ShadowingField(double sigma_db, double correlation_length_m, int components)
    : sigma_(sigma_db),
      length_(correlation_length_m),
      components_(components),
      amplitude_(sigma_db * std::sqrt(2.0 / components)) {}

std::size_t ShadowingField::addTag(std::uint64_t seed) {
  Random rng(seed);
  for (int i = 0; i < components_; ++i) {
    Eigen::Vector4d w;
    w << rng.normal() / length_, rng.normal() / length_, rng.normal() / length_, rng.uniform(0.0, 2.0 * M_PI);
    waves_.push_back(w);
  }
  return waves_.size() / components_ - 1;
}

double ShadowingField::valueDb(std::size_t tag, const Eigen::Vector3d& p) const {
  if (sigma_ <= 0.0) return 0.0;
  double sum = 0.0;
  const Eigen::Vector4d* w = &waves_[tag * components_];
  for (int i = 0; i < components_; ++i) sum += std::cos(w[i].x() * p.x() + w[i].y() * p.y() + w[i].z() * p.z() + w[i].w());
  return amplitude_ * sum;
}

}  // namespace rfid_sim_reader
