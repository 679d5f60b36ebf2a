// The odometry stream as the filter needs it: poses at the inventory stamps (linear interpolation between
// the two odometry messages around a stamp), with bad input absorbed and counted rather than trusted:
// out-of-order messages are dropped, a jump (odometry reset, a glitch) is re-anchored so that it adds no
// motion beyond the previous velocity, and a gap (no message for longer than max_gap) is counted and bridged by interpolation.
#pragma once

#include <cstddef>
#include <deque>
#include <string>

#include "rfid_core/ParameterTable.h"
#include "rfid_core/Pose2.h"

namespace rfid_trajectory_pf {

using rfid_core::Pose2;
using rfid_core::wrapAngle;

struct OdometryTrackerParams {
  double max_gap = 1.0;        // s between consecutive messages before it counts as a gap
  double max_speed = 3.0;      // m/s; faster apparent motion between two messages is a jump
  double max_turn_rate = 6.0;  // rad/s; likewise for heading
  double horizon = 60.0;       // s of history kept for interpolation
  void addParameters(rfid_core::ParameterTable& table, const std::string& prefix = "");
  void validate() const;
};

struct OdometryCounters {
  std::size_t messages = 0;
  std::size_t out_of_order = 0;  // dropped
  std::size_t jumps = 0;         // re-anchored
  std::size_t gaps = 0;          // bridged
  std::size_t non_finite = 0;    // dropped
};

class OdometryTracker {
 public:
  explicit OdometryTracker(const OdometryTrackerParams& params = {});
  // Returns false if the message was dropped.
  bool add(double stamp, const Pose2& pose);
  // Pose (jump-corrected) at `stamp`; false if `stamp` lies outside the kept history.
  bool poseAt(double stamp, Pose2& out) const;
  bool empty() const { return poses_.empty(); }
  double newestStamp() const { return poses_.back().stamp; }
  double oldestStamp() const { return poses_.front().stamp; }
  const OdometryCounters& counters() const { return counters_; }

 private:
  struct Stamped {
    double stamp;
    Pose2 pose;  // corrected
  };
  OdometryTrackerParams params_;
  std::deque<Stamped> poses_;
  Pose2 offset_;          // corrected = offset ⊕ raw
  Pose2 last_raw_;
  OdometryCounters counters_;
};

}  // namespace rfid_trajectory_pf
