// Absolute pose errors of an estimated trajectory against the ground truth, without any alignment (the
// floor gives poses in the map frame, so an offset is an error, not a nuisance): for every estimated pose,
// the truth interpolated at its stamp; position error in the plane and absolute heading error.
#pragma once

#include <vector>

#include "rfid_sensor_model/ErrorStatistics.h"
#include "rfid_core/TumTrajectory.h"

namespace rfid_floor_localizer {

struct PoseErrorSample {
  double stamp;
  double position;  // m
  double heading;   // rad, in [0, π]
};

struct PoseEvaluation {
  std::vector<PoseErrorSample> samples;
  rfid_sensor_model::ErrorStatistics position;  // m
  rfid_sensor_model::ErrorStatistics heading;   // rad
  std::size_t outside_truth = 0;                // estimates outside the truth's time span (skipped)
};

PoseEvaluation evaluatePoses(const std::vector<rfid_core::StampedPose>& estimate,
                             const std::vector<rfid_core::StampedPose>& truth);

}  // namespace rfid_floor_localizer
