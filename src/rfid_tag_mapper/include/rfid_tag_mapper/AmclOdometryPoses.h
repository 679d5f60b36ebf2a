// Robot poses for pose_source amcl: the map -> base pose at any stamp as the newest AMCL update not after
// it, carried forward by odometry, map->base(t) = amcl(t_a) * odom(t_a)^-1 * odom(t). AMCL updates only
// every 0.2 m or 30 degrees (its defaults), so the odometry since then fills the gap. Odometry is
// interpolated (position linearly, orientation by slerp); nothing outside the buffered span is returned.
// Not synchronised: the node holds its pose lock around every call.
#pragma once

#include <Eigen/Geometry>
#include <deque>
#include <optional>

namespace rfid_tag_mapper {

struct StampedIsometry {
  double stamp = 0.0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

// The pose of a time-ordered buffer at t, interpolated (nothing outside its span).
std::optional<Eigen::Isometry3d> interpolatePose(const std::deque<StampedIsometry>& buffer, double t);

class AmclOdometryPoses {
 public:
  static constexpr std::size_t kAmclKept = 50;    // AMCL updates kept
  static constexpr double kOdometryKept = 60.0;   // s of odometry kept behind the newest

  // Whether a message with this stamp goes back in time against the buffer's newest (a jump: the caller
  // resets every pose buffer before adding it).
  bool amclJumpsBack(double stamp) const { return !amcl_.empty() && stamp < amcl_.back().stamp; }
  bool odometryJumpsBack(double stamp) const { return !odom_.empty() && stamp < odom_.back().stamp; }
  void addAmcl(double stamp, const Eigen::Isometry3d& map_base);
  void addOdometry(double stamp, const Eigen::Isometry3d& odom_base);
  // Odometry has reached `stamp`: the odometry part of a round's pose at that stamp is known.
  bool covers(double stamp) const { return !odom_.empty() && odom_.back().stamp >= stamp; }
  // An AMCL update at or after `stamp` has arrived: updates arrive in stamp order on one topic, so the one a
  // round at that stamp composes (the newest not after it) can no longer change.
  bool amclReached(double stamp) const { return !amcl_.empty() && amcl_.back().stamp >= stamp; }
  std::optional<Eigen::Isometry3d> basePose(double stamp) const;
  // odom -> base at the stamp (interpolated), for the odometry baselines of phase pairs.
  std::optional<Eigen::Isometry3d> odometryPose(double stamp) const { return interpolatePose(odom_, stamp); }
  void clear();

 private:
  std::deque<StampedIsometry> odom_;  // odom -> base
  std::deque<StampedIsometry> amcl_;  // map -> base
};

}  // namespace rfid_tag_mapper
