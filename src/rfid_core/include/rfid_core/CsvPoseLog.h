// Robot poses logged outside ROS (issue #8), one per line: `time, x, y, yaw` — the pose of the robot base
// in the map frame (m, m, rad), time in s, > 0, < 2^32 and strictly increasing (two poses at one stamp
// would be ambiguous for tf). Same line rules as CsvReadLog: comma-separated, '#' and blank lines skipped,
// optional header `time,x,y,yaw`; a file without poses is refused. Refusals read "<file>:<line>: <problem>"
// (std::runtime_error).
#pragma once

#include <string>
#include <vector>

namespace rfid_core {

struct CsvPose {
  double stamp = 0.0;
  double x = 0.0, y = 0.0, yaw = 0.0;
  int line = 0;
};

class CsvPoseLog {
 public:
  static CsvPoseLog read(const std::string& path);

  const std::string& path() const { return path_; }
  const std::vector<CsvPose>& poses() const { return poses_; }

 private:
  std::string path_;
  std::vector<CsvPose> poses_;
};

}  // namespace rfid_core
