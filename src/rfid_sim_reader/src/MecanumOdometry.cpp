#include "rfid_sim_reader/MecanumOdometry.h"

#include <cmath>

namespace rfid_sim_reader {

rfid_core::ParameterTable MecanumNoise::table() {
  rfid_core::ParameterTable t("mecanum odometry");
  const char* rows[3] = {"x", "y", "theta"};
  const char* cols[4] = {"x", "y", "theta", "phi"};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c)
      t.add(std::string("alpha_") + rows[r] + "_" + cols[c], alpha(r, c), 0.0, 2.0,
            "Heß & Röhrig Eq. 5: sigma_" + std::string(rows[r]) + " per |delta " + cols[c] + "|");
  t.add("coupling_per_distance", coupling_per_distance, 0.0, 10.0, "rad/m, std of the coupling error increment");
  t.add("scale_x_sigma", scale_x_sigma, 0.0, 0.5, "fraction, systematic x scale (per run)");
  t.add("scale_y_sigma", scale_y_sigma, 0.0, 0.5, "fraction, systematic y scale (per run)");
  t.add("scale_yaw_sigma", scale_yaw_sigma, 0.0, 0.5, "fraction, systematic yaw scale (per run)");
  return t;
}

MecanumOdometry::MecanumOdometry(const MecanumNoise& noise, std::uint64_t seed)
    : noise_(noise), rng_(Random::mix(seed, Random::hash("mecanum_odometry"))) {
  scale_ << 1.0 + noise_.scale_x_sigma * rng_.normal(), 1.0 + noise_.scale_y_sigma * rng_.normal(),
      1.0 + noise_.scale_yaw_sigma * rng_.normal();
}

MecanumMeasurement MecanumOdometry::measure(const BodyIncrement& truth) {
  MecanumMeasurement m;
  const double moved = std::hypot(truth.dx, truth.dy);
  m.coupling_delta = noise_.coupling_per_distance * moved * rng_.normal();
  coupling_error_ += m.coupling_delta;
  const Eigen::Vector4d u(std::fabs(truth.dx), std::fabs(truth.dy), std::fabs(truth.dyaw), std::fabs(m.coupling_delta));
  const Eigen::Vector3d sigma = noise_.alpha * u;
  // Eq. 4 says truth = odometry + ε, so the encoders report the truth minus ε.
  m.odometry.dx = truth.dx * scale_.x() - sigma.x() * rng_.normal();
  m.odometry.dy = truth.dy * scale_.y() - sigma.y() * rng_.normal();
  m.odometry.dyaw = truth.dyaw * scale_.z() - sigma.z() * rng_.normal();
  return m;
}

}  // namespace rfid_sim_reader
