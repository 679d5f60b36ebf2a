#include "rfid_sim_reader/PoseLog.h"

#include "rfid_core/ConfigError.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace rfid_sim_reader {

namespace {

std::vector<std::string> split(const std::string& line, bool tum) {
  std::vector<std::string> out;
  if (tum) {
    std::istringstream in(line);
    std::string f;
    while (in >> f) out.push_back(f);
    return out;
  }
  std::string f;
  std::istringstream in(line);
  while (std::getline(in, f, ',')) {
    const auto b = f.find_first_not_of(" \t"), e = f.find_last_not_of(" \t");
    out.push_back(b == std::string::npos ? "" : f.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

double number(const std::string& s, const std::string& where) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v))
    throw rfid_core::ConfigError(where + ": '" + s + "' is not a finite number");
  return v;
}

}  // namespace

PoseLog PoseLog::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw rfid_core::ConfigError(path + ": cannot open pose log");
  std::vector<TimedPose> poses;
  std::string line;
  int line_no = 0;
  int format = 0;  // 0 unknown, 1 csv, 2 tum
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find('\0') != std::string::npos) throw rfid_core::ConfigError(path + ":" + std::to_string(line_no) + ": NUL byte");
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::string where = path + ":" + std::to_string(line_no);
    if (format == 0) {
      format = line.find(',') != std::string::npos ? 1 : 2;
      if (format == 1 && split(line, false) == std::vector<std::string>{"time", "x", "y", "yaw"}) continue;
    }
    const auto f = split(line, format == 2);
    TimedPose p;
    if (format == 1) {
      if (f.size() != 4) throw rfid_core::ConfigError(where + ": expected 4 fields time,x,y,yaw, got " + std::to_string(f.size()));
      p.t = number(f[0], where);
      p.pose = {number(f[1], where), number(f[2], where), wrapAngle(number(f[3], where))};
    } else {
      if (f.size() != 8) throw rfid_core::ConfigError(where + ": expected 8 TUM fields t x y z qx qy qz qw, got " + std::to_string(f.size()));
      double v[8];
      for (int i = 0; i < 8; ++i) v[i] = number(f[i], where);
      const double qx = v[4], qy = v[5], qz = v[6], qw = v[7];
      if (std::hypot(std::hypot(qx, qy), std::hypot(qz, qw)) < 1e-9) throw rfid_core::ConfigError(where + ": zero quaternion");
      p.t = v[0];
      p.pose = {v[1], v[2], rfid_core::yawOfQuaternion(qw, qx, qy, qz)};
    }
    if (!(p.t > 0.0 && p.t < 4e9)) throw rfid_core::ConfigError(where + ": time must be in (0, 4e9) s");
    if (!poses.empty() && !(p.t > poses.back().t)) throw rfid_core::ConfigError(where + ": time must increase strictly");
    poses.push_back(p);
  }
  if (poses.size() < 2) throw rfid_core::ConfigError(path + ": a pose log needs at least 2 poses");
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
