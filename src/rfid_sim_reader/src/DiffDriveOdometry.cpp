#include "rfid_sim_reader/DiffDriveOdometry.h"

#include <cmath>

namespace rfid_sim_reader {

rfid_core::ParameterTable DiffDriveNoise::table() {
  rfid_core::ParameterTable t("differential-drive odometry");
  t.add("distance_sigma", distance_sigma, 0.0, 1.0, "m/sqrt(m), random distance error");
  t.add("heading_per_distance", heading_per_distance, 0.0, 1.0, "rad/sqrt(m), random heading error per distance");
  t.add("heading_per_turn", heading_per_turn, 0.0, 1.0, "rad/sqrt(rad), random heading error per turn");
  t.add("distance_scale_sigma", distance_scale_sigma, 0.0, 0.5, "fraction, systematic distance scale (per run)");
  t.add("rotation_scale_sigma", rotation_scale_sigma, 0.0, 0.5, "fraction, systematic rotation scale (per run)");
  t.add("curvature_bias_sigma", curvature_bias_sigma, 0.0, 0.5, "rad/m, systematic curvature (per run)");
  return t;
}

DiffDriveOdometry::DiffDriveOdometry(const DiffDriveNoise& noise, std::uint64_t seed)
    : noise_(noise), rng_(Random::mix(seed, Random::hash("diff_drive_odometry"))) {
  distance_scale_ = 1.0 + noise_.distance_scale_sigma * rng_.normal();
  rotation_scale_ = 1.0 + noise_.rotation_scale_sigma * rng_.normal();
  curvature_bias_ = noise_.curvature_bias_sigma * rng_.normal();
}

BodyIncrement DiffDriveOdometry::measure(const BodyIncrement& truth) {
  const double ds = std::hypot(truth.dx, truth.dy);
  const double dth = std::fabs(truth.dyaw);
  BodyIncrement m;
  m.dx = truth.dx * distance_scale_ + noise_.distance_sigma * std::sqrt(ds) * rng_.normal();
  m.dy = 0.0;
  const double sigma_yaw = std::sqrt(noise_.heading_per_distance * noise_.heading_per_distance * ds +
                                     noise_.heading_per_turn * noise_.heading_per_turn * dth);
  m.dyaw = truth.dyaw * rotation_scale_ + curvature_bias_ * truth.dx + sigma_yaw * rng_.normal();
  return m;
}

}  // namespace rfid_sim_reader
