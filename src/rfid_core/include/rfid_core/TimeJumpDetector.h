// Notices time running backwards: `rosbag play --loop` restarting, a bag replayed after a live run, or
// /clock reset to 0. Estimators that buffer poses or integrate odometry must reset on such a jump rather
// than interpolate across it or wait forever for "newer" data. ROS-free: it sees seconds, from message
// stamps or from ros::Time::now() (ros/ClockWatch.h).
#pragma once

#include <cstdint>

namespace rfid_core {

class TimeJumpDetector {
 public:
  // A step back of more than `tolerance` seconds is a jump; smaller ones are ordinary reordering.
  explicit TimeJumpDetector(double tolerance = 1.0);

  enum class Result { kFirst, kForward, kSmallBackward, kJumpBack, kInvalid };

  // Feeds one time. kInvalid: t is 0, negative or not finite (sim time before the first /clock) and is
  // not remembered. kJumpBack: t lies more than the tolerance before the latest time seen; the latest time
  // becomes t, so the jump is reported once.
  Result observe(double t);

  void reset();
  bool started() const { return started_; }
  double latest() const { return latest_; }
  std::uint64_t jumps() const { return jumps_; }
  double tolerance() const { return tolerance_; }

 private:
  double tolerance_;
  double latest_ = 0.0;
  bool started_ = false;
  std::uint64_t jumps_ = 0;
};

}  // namespace rfid_core
