#include "rfid_floor_localizer/PoseEvaluation.h"

#include <cmath>

#include "rfid_core/Pose2.h"

namespace rfid_floor_localizer {

using rfid_core::compose;
using rfid_core::inverse;
using rfid_core::PoseVector;
using rfid_core::rotation2;
using rfid_core::wrapAngle;

PoseEvaluation evaluatePoses(const std::vector<rfid_core::StampedPose>& estimate,
                             const std::vector<rfid_core::StampedPose>& truth) {
  PoseEvaluation out;
  out.samples.reserve(estimate.size());
  rfid_core::StampedPose t;
  for (const auto& e : estimate) {
    if (!rfid_core::interpolatePose(truth, e.stamp, t)) {
      ++out.outside_truth;
      continue;
    }
    const double dp = (e.position.head<2>() - t.position.head<2>()).norm();
    const double dh = std::abs(wrapAngle(e.yaw() - t.yaw()));
    out.samples.push_back({e.stamp, dp, dh});
    out.position.add(dp);
    out.heading.add(dh);
  }
  return out;
}

}  // namespace rfid_floor_localizer
