#include "rfid_sim_reader/PoseLog.h"

#include "rfid_core/ConfigError.h"
#include "rfid_core/CsvPoseLog.h"
#include "rfid_core/TumTrajectory.h"

#include <algorithm>
#include <fstream>
#include <stdexcept>

namespace rfid_sim_reader {

namespace {

// The first data line (not blank, not a '#' comment) holds a comma: a CSV pose log, else TUM.
bool looksLikeCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw rfid_core::ConfigError(path + ": cannot open pose log");
  std::string line;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    return line.find(',') != std::string::npos;
  }
  return true;  // no data: the CSV reader says "no poses"
}

}  // namespace

PoseLog PoseLog::load(const std::string& path) {
  std::vector<TimedPose> poses;
  try {
    if (looksLikeCsv(path)) {
      const rfid_core::CsvPoseLog log = rfid_core::CsvPoseLog::read(path);
      for (const auto& p : log.poses()) poses.push_back({p.stamp, {p.x, p.y, wrapAngle(p.yaw)}});
    } else {
      for (const auto& p : rfid_core::readTum(path)) poses.push_back({p.stamp, {p.position.x(), p.position.y(), p.yaw()}});
    }
  } catch (const rfid_core::ConfigError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw rfid_core::ConfigError(e.what());
  }
  if (poses.size() < 2) throw rfid_core::ConfigError(path + ": a pose log needs at least 2 poses");
  if (!(poses.front().t > 0.0)) throw rfid_core::ConfigError(path + ": times must be > 0 s");
  for (std::size_t i = 1; i < poses.size(); ++i) {
    // CSV logs are checked by their reader; a TUM file may repeat a stamp, which a route cannot.
    if (!(poses[i].t > poses[i - 1].t)) {
      throw rfid_core::ConfigError(path + ": pose " + std::to_string(i + 1) + ": time must increase strictly");
    }
  }
  return PoseLog(std::move(poses));
}

Pose2 PoseLog::at(double t) const {
  if (t <= poses_.front().t) return poses_.front().pose;
  if (t >= poses_.back().t) return poses_.back().pose;
  const auto hi = std::lower_bound(poses_.begin(), poses_.end(), t, [](const TimedPose& p, double x) { return p.t < x; });
  const auto lo = hi - 1;
  const double f = (t - lo->t) / (hi->t - lo->t);
  const double dyaw = wrapAngle(hi->pose.theta - lo->pose.theta);
  return {lo->pose.x + f * (hi->pose.x - lo->pose.x), lo->pose.y + f * (hi->pose.y - lo->pose.y),
          wrapAngle(lo->pose.theta + f * dyaw)};
}

}  // namespace rfid_sim_reader
