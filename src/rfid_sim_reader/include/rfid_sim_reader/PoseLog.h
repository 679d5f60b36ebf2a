// A recorded route: planar poses of the robot base over time, read from a CSV pose log (`time,x,y,yaw`,
// the column format of rfid_sensor_model's import_csv) or a TUM trajectory (`t x y z qx qy qz qw`). A
// scenario with `path: {pose_log: <file>}` drives the simulated robot exactly along it, so that a real
// recording's own route past its own tags can be simulated and compared read for read.
#pragma once

#include "rfid_sim_reader/BodyIncrement.h"

#include <string>
#include <vector>

namespace rfid_sim_reader {

struct TimedPose {
  double t = 0.0;
  Pose2 pose;
};

class PoseLog {
 public:
  PoseLog() = default;
  explicit PoseLog(std::vector<TimedPose> poses) : poses_(std::move(poses)) {}
  // Reads a CSV pose log (rfid_core::CsvPoseLog: `time,x,y,yaw`) or, if the file's first data line has no
  // comma, a TUM file (rfid_core::readTum). Times > 0 and strictly increasing, >= 2 poses; refusals are
  // rfid_core::ConfigError "<file>:<line>: <problem>".
  static PoseLog load(const std::string& path);

  bool empty() const { return poses_.empty(); }
  double startTime() const { return poses_.front().t; }
  double endTime() const { return poses_.back().t; }
  // Pose at time t: linear in x/y, shortest-way in yaw; held at the ends.
  Pose2 at(double t) const;
  const std::vector<TimedPose>& poses() const { return poses_; }

 private:
  std::vector<TimedPose> poses_;
};

}  // namespace rfid_sim_reader
