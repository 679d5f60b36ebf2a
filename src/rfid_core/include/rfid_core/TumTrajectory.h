// Trajectories in the TUM format (`t x y z qx qy qz qw` per line, '#' comments): the ground truth written by
// the simulator's dataset generator and the estimates written by the offline twins.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace rfid_core {

struct StampedPose {
  double stamp = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  double yaw() const;
};

// Throws std::runtime_error "<file>:<line>: <problem>" on fewer or more than 8 numbers, a non-number, a
// non-finite value, a quaternion that is not normalized, a stamp earlier than the previous line's, and
// "<file>: ..." on a file without poses.
std::vector<StampedPose> readTum(const std::string& path);
// Writes to `path.tmp` and renames, so a reader never sees a half-written file.
void writeTum(const std::string& path, const std::vector<StampedPose>& poses);
// Pose at time t by linear interpolation of position and slerp of orientation; false outside the range.
bool interpolatePose(const std::vector<StampedPose>& poses, double t, StampedPose& out);

}  // namespace rfid_core
