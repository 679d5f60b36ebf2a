#include "rfid_core/TumTrajectory.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "rfid_core/AtomicFile.h"
#include "rfid_core/Pose2.h"

namespace rfid_core {

double StampedPose::yaw() const {
  const Eigen::Quaterniond& q = orientation;
  return yawOfQuaternion(q.w(), q.x(), q.y(), q.z());
}

std::vector<StampedPose> readTum(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open TUM trajectory");
  std::vector<StampedPose> poses;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    double v[8];
    for (int i = 0; i < 8; ++i) {
      if (!(fields >> v[i])) {
        throw std::runtime_error(path + ":" + std::to_string(line_number) +
                                 ": expected 8 numbers 't x y z qx qy qz qw', got fewer or a non-number");
      }
      if (!std::isfinite(v[i])) {
        throw std::runtime_error(path + ":" + std::to_string(line_number) + ": non-finite value");
      }
    }
    std::string rest;
    if (fields >> rest) {
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": extra text '" + rest +
                               "' after 8 numbers");
    }
    StampedPose p;
    p.stamp = v[0];
    p.position = Eigen::Vector3d(v[1], v[2], v[3]);
    p.orientation = Eigen::Quaterniond(v[7], v[4], v[5], v[6]);
    const double norm = p.orientation.norm();
    if (std::abs(norm - 1.0) > 1e-3) {
      throw std::runtime_error(path + ":" + std::to_string(line_number) +
                               ": quaternion is not normalized (norm " + std::to_string(norm) + ")");
    }
    p.orientation.normalize();
    if (!poses.empty() && p.stamp < poses.back().stamp) {
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": stamp " +
                               std::to_string(p.stamp) + " is earlier than the previous line's");
    }
    poses.push_back(p);
  }
  if (in.bad()) throw std::runtime_error(path + ": read error after line " + std::to_string(line_number));
  // A file without a single pose is an empty or truncated file, never a trajectory.
  if (poses.empty()) throw std::runtime_error(path + ": no poses (empty file or only comments)");
  return poses;
}

void writeTum(const std::string& path, const std::vector<StampedPose>& poses) {
  std::ostringstream out;
  out << "# t x y z qx qy qz qw\n";
  char buffer[256];
  for (const auto& p : poses) {
    const Eigen::Quaterniond q = p.orientation.normalized();
    std::snprintf(buffer, sizeof(buffer), "%.9f %.6f %.6f %.6f %.9f %.9f %.9f %.9f\n", p.stamp,
                  p.position.x(), p.position.y(), p.position.z(), q.x(), q.y(), q.z(), q.w());
    out << buffer;
  }
  writeFileAtomically(path, out.str());
}

bool interpolatePose(const std::vector<StampedPose>& poses, double t, StampedPose& out) {
  if (poses.empty() || !(t >= poses.front().stamp) || !(t <= poses.back().stamp)) return false;
  const auto upper = std::upper_bound(poses.begin(), poses.end(), t,
                                      [](double s, const StampedPose& p) { return s < p.stamp; });
  if (upper == poses.end()) {
    out = poses.back();
    out.stamp = t;
    return true;
  }
  const StampedPose& b = *upper;
  const StampedPose& a = *(upper - 1);
  const double dt = b.stamp - a.stamp;
  const double u = dt > 0.0 ? (t - a.stamp) / dt : 0.0;
  out.stamp = t;
  out.position = a.position + u * (b.position - a.position);
  out.orientation = a.orientation.slerp(u, b.orientation);
  return true;
}

}  // namespace rfid_core
