#include "rfid_core/CsvPoseLog.h"

#include "rfid_core/CsvRows.h"

namespace rfid_core {

namespace {
constexpr double kMaxStamp = 4294967295.0;  // ros::Time holds unsigned 32-bit seconds
}  // namespace

CsvPoseLog CsvPoseLog::read(const std::string& path) {
  CsvRows rows(path, {{"time", "x", "y", "yaw"}});
  CsvPoseLog log;
  log.path_ = path;
  std::vector<std::string> f;
  while (rows.next(f)) {
    CsvPose p;
    p.line = rows.line();
    p.stamp = rows.finite(f[0], "time");
    if (!(p.stamp > 0.0 && p.stamp < kMaxStamp)) rows.fail("time " + f[0] + " is outside (0, 2^32) s");
    if (!log.poses_.empty() && !(p.stamp > log.poses_.back().stamp)) {
      rows.fail("time " + f[0] + " is not later than the previous pose's (line " +
                std::to_string(log.poses_.back().line) + "): poses must be in strictly increasing time");
    }
    p.x = rows.finite(f[1], "x");
    p.y = rows.finite(f[2], "y");
    p.yaw = rows.finite(f[3], "yaw");
    log.poses_.push_back(p);
  }
  if (log.poses_.empty()) rows.fail("no poses in the file");
  return log;
}

}  // namespace rfid_core
