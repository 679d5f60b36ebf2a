#include "rfid_trajectory_pf/OdometryMotionModel.h"

#include "rfid_core/ParameterTable.h"

#include <cmath>
#include <stdexcept>

namespace rfid_trajectory_pf {

void OdometryMotionParams::addParameters(rfid_core::ParameterTable& t, const std::string& prefix) {
  t.add(prefix + "rot_per_rot", rot_per_rot, 0.0, 10.0, "rad of heading std per rad turned (paper: 0.05)");
  t.add(prefix + "rot_per_trans", rot_per_trans, 0.0, 10.0, "rad of heading std per m driven");
  t.add(prefix + "trans_per_trans", trans_per_trans, 0.0, 10.0, "m of position std (each axis) per m driven");
  t.add(prefix + "trans_per_rot", trans_per_rot, 0.0, 10.0, "m of position std per rad turned");
  t.add(prefix + "min_rot_std", min_rot_std, 0.0, 1.0, "rad per step, added always (slip while standing)");
  t.add(prefix + "min_trans_std", min_trans_std, 0.0, 1.0, "m per step, added always");
}

void OdometryMotionParams::validate() const {
  OdometryMotionParams copy = *this;
  rfid_core::ParameterTable t("trajectory motion model");
  copy.addParameters(t);
  t.validate();
}

OdometryMotionModel::OdometryMotionModel(const OdometryMotionParams& params) : params_(params) {
  params_.validate();
}

double OdometryMotionModel::rotationStd(const Pose2& u) const {
  return params_.rot_per_rot * std::abs(u.theta) + params_.rot_per_trans * std::hypot(u.x, u.y) +
         params_.min_rot_std;
}

double OdometryMotionModel::translationStd(const Pose2& u) const {
  return params_.trans_per_trans * std::hypot(u.x, u.y) + params_.trans_per_rot * std::abs(u.theta) +
         params_.min_trans_std;
}

Pose2 OdometryMotionModel::sample(const Pose2& pose, const Pose2& u, std::mt19937_64& rng) const {
  std::normal_distribution<double> unit(0.0, 1.0);
  const double rot_std = rotationStd(u);
  const double trans_std = translationStd(u);
  const double dtheta = rot_std * unit(rng);
  Pose2 noisy = u;
  noisy.x += trans_std * unit(rng);
  noisy.y += trans_std * unit(rng);
  noisy.theta = u.theta + dtheta;
  // Half of the heading error already tilts this step's translation (the robot turned while driving).
  const double c = std::cos(0.5 * dtheta), s = std::sin(0.5 * dtheta);
  const double x = c * noisy.x - s * noisy.y, y = s * noisy.x + c * noisy.y;
  noisy.x = x;
  noisy.y = y;
  return compose(pose, noisy);
}

}  // namespace rfid_trajectory_pf
