#include "rfid_sim_reader/AmclStandIn.h"

#include <cmath>

namespace rfid_sim_reader {

rfid_core::ParameterTable AmclParams::table() {
  rfid_core::ParameterTable t("amcl stand-in");
  t.add("sigma_xy", sigma_xy, 0.0, 5.0, "m, std of the position error");
  t.add("sigma_yaw", sigma_yaw, 0.0, 1.0, "rad, std of the heading error");
  t.add("correlation_distance", correlation_distance, 0.01, 1000.0, "m travelled to decorrelate");
  t.add("radians_to_metres", radians_to_metres, 0.0, 10.0, "m per rad of rotation");
  t.add("update_min_d", update_min_d, 0.0, 10.0, "m, amcl update_min_d");
  t.add("update_min_a", update_min_a, 0.0, 6.3, "rad, amcl update_min_a");
  t.add("tf_rate", tf_rate, 0.1, 100.0, "Hz, map->odom publication rate");
  return t;
}

AmclStandIn::AmclStandIn(const AmclParams& params, std::uint64_t seed)
    : params_(params), rng_(Random::mix(seed, Random::hash("amcl_stand_in"))) {}

bool AmclStandIn::update(const Pose2& truth) {
  const Eigen::Vector3d sigma(params_.sigma_xy, params_.sigma_xy, params_.sigma_yaw);
  if (!started_) {
    started_ = true;
    last_truth_ = truth;
    for (int i = 0; i < 3; ++i) error_[i] = sigma[i] * rng_.normal();
  } else {
    const double moved = std::hypot(truth.x - last_truth_.x, truth.y - last_truth_.y);
    const double turned = std::fabs(wrapAngle(truth.theta - last_truth_.theta));
    if (moved < params_.update_min_d && turned < params_.update_min_a) return false;
    const double rho = std::exp(-(moved + params_.radians_to_metres * turned) / params_.correlation_distance);
    const double innovation = std::sqrt(1.0 - rho * rho);
    for (int i = 0; i < 3; ++i) error_[i] = rho * error_[i] + innovation * sigma[i] * rng_.normal();
    last_truth_ = truth;
  }
  estimate_ = {truth.x + error_.x(), truth.y + error_.y(), wrapAngle(truth.theta + error_.z())};
  return true;
}

}  // namespace rfid_sim_reader
