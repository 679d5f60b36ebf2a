// Recent true poses with their times, interpolated at any instant: the readers evaluate the antenna
// pose at the middle of each dwell (UHF) or at the poll instant (HF), between odometry samples.
#pragma once

#include "rfid_sim_reader/BodyIncrement.h"

#include <deque>
#include <utility>

namespace rfid_sim_reader {

class PoseHistory {
 public:
  explicit PoseHistory(double keep_seconds = 1e12) : keep_(keep_seconds) {}
  // Times must not decrease.
  void push(double t, const Pose2& pose);
  bool empty() const { return poses_.empty(); }
  double newest() const { return poses_.back().first; }
  // Linear in x, y and the shortest way in yaw; clamped to the first/last pose outside the range.
  Pose2 at(double t) const;

 private:
  double keep_;
  std::deque<std::pair<double, Pose2>> poses_;
};

}  // namespace rfid_sim_reader
