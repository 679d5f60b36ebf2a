#include "rfid_sim_reader/PoseHistory.h"

#include <algorithm>

namespace rfid_sim_reader {

void PoseHistory::push(double t, const Pose2& pose) {
  if (!poses_.empty() && t < poses_.back().first) return;
  poses_.emplace_back(t, pose);
  while (poses_.size() > 2 && poses_.front().first < t - keep_) poses_.pop_front();
}

Pose2 PoseHistory::at(double t) const {
  if (poses_.empty()) return {};
  if (t <= poses_.front().first) return poses_.front().second;
  if (t >= poses_.back().first) return poses_.back().second;
  const auto it = std::upper_bound(poses_.begin(), poses_.end(), t,
                                   [](double v, const std::pair<double, Pose2>& p) { return v < p.first; });
  const auto& b = *it;
  const auto& a = *(it - 1);
  const double f = (t - a.first) / (b.first - a.first);
  return {a.second.x + f * (b.second.x - a.second.x), a.second.y + f * (b.second.y - a.second.y),
          wrapAngle(a.second.theta + f * wrapAngle(b.second.theta - a.second.theta))};
}

}  // namespace rfid_sim_reader
