#include "rfid_floor_localizer/PoseEvaluation.h"

#include <cmath>

#include "rfid_floor_localizer/Pose2.h"

namespace rfid_floor_localizer {

PoseEvaluation evaluatePoses(const std::vector<rfid_sensor_model::StampedPose>& estimate,
                             const std::vector<rfid_sensor_model::StampedPose>& truth) {
  PoseEvaluation out;
  out.samples.reserve(estimate.size());
  rfid_sensor_model::StampedPose t;
  for (const auto& e : estimate) {
    if (!rfid_sensor_model::interpolatePose(truth, e.stamp, t)) {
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
