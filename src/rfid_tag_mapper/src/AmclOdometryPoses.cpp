#include "rfid_tag_mapper/AmclOdometryPoses.h"

#include <algorithm>

namespace rfid_tag_mapper {

std::optional<Eigen::Isometry3d> interpolatePose(const std::deque<StampedIsometry>& buf, double t) {
  if (buf.empty() || t < buf.front().stamp || t > buf.back().stamp) return std::nullopt;
  auto hi = std::lower_bound(buf.begin(), buf.end(), t, [](const StampedIsometry& e, double v) { return e.stamp < v; });
  if (hi == buf.begin()) return hi->pose;
  auto lo = hi - 1;
  const double span = hi->stamp - lo->stamp;
  const double a = span > 0.0 ? (t - lo->stamp) / span : 0.0;
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = (1.0 - a) * lo->pose.translation() + a * hi->pose.translation();
  out.linear() = Eigen::Quaterniond(lo->pose.linear()).slerp(a, Eigen::Quaterniond(hi->pose.linear())).toRotationMatrix();
  return out;
}

void AmclOdometryPoses::addAmcl(double stamp, const Eigen::Isometry3d& map_base) {
  amcl_.push_back({stamp, map_base});
  while (amcl_.size() > kAmclKept) amcl_.pop_front();
}

void AmclOdometryPoses::addOdometry(double stamp, const Eigen::Isometry3d& odom_base) {
  odom_.push_back({stamp, odom_base});
  while (!odom_.empty() && odom_.front().stamp < stamp - kOdometryKept) odom_.pop_front();
}

std::optional<Eigen::Isometry3d> AmclOdometryPoses::basePose(double stamp) const {
  // t_a: the newest AMCL update not after the stamp.
  const StampedIsometry* a = nullptr;
  for (auto it = amcl_.rbegin(); it != amcl_.rend(); ++it) {
    if (it->stamp <= stamp) {
      a = &*it;
      break;
    }
  }
  if (a == nullptr) return std::nullopt;
  const auto oa = interpolatePose(odom_, a->stamp);
  const auto ot = interpolatePose(odom_, stamp);
  if (!oa || !ot) return std::nullopt;
  return a->pose * oa->inverse() * *ot;
}

void AmclOdometryPoses::clear() {
  odom_.clear();
  amcl_.clear();
}

}  // namespace rfid_tag_mapper
