// The /diagnostics status of a node (library rfid_core_ros): one diagnostic_updater task that
// reports the node's own state plus every DropCounters kind, published on a wall timer so that it keeps
// coming while sim time stands still (paused bag, use_sim_time before the first /clock).
// drop() counts a refused input and logs the first of each kind in full, later ones at most every
// `log_period` seconds per kind, so a flood of bad reads neither goes unnoticed nor floods the log.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

#include <functional>
#include <map>
#include <mutex>
#include <string>

#include "rfid_core/DropCounters.h"

namespace rfid_core {

class NodeDiagnostics {
 public:
  using StatusFunction = std::function<void(diagnostic_updater::DiagnosticStatusWrapper&)>;

  // `task` names the status entry (e.g. "tag mapper"); `status` fills the summary and the node's own
  // values; without a summary from it the level is OK, or WARN once anything was dropped.
  NodeDiagnostics(ros::NodeHandle& nh, ros::NodeHandle& pnh, const std::string& hardware_id,
                  const std::string& task, StatusFunction status, double period = 1.0, double log_period = 10.0)
      : updater_(nh, pnh), status_(std::move(status)), log_period_(log_period) {
    updater_.setHardwareID(hardware_id);
    updater_.add(task, this, &NodeDiagnostics::fill);
    timer_ = nh.createWallTimer(ros::WallDuration(period), [this](const ros::WallTimerEvent&) { updater_.force_update(); });
  }

  // Declares a kind so that it is reported as 0 from the start.
  void declare(const std::string& kind) {
    std::lock_guard<std::mutex> lock(mutex_);
    drops_.declare(kind);
  }

  // Counts n refused inputs of `kind`; `detail` says what was wrong with this one (for the log).
  void drop(const std::string& kind, const std::string& detail = "", std::uint64_t n = 1) {
    std::lock_guard<std::mutex> lock(mutex_);
    const bool first = drops_.add(kind, n);
    const ros::WallTime now = ros::WallTime::now();
    auto it = last_log_.find(kind);
    if (first || it == last_log_.end() || (now - it->second).toSec() >= log_period_) {
      last_log_[kind] = now;
      ROS_WARN_STREAM(ros::this_node::getName() << ": dropped (" << kind << ", " << drops_.count(kind)
                      << " so far)" << (detail.empty() ? "" : ": " + detail));
    }
  }

  std::uint64_t count(const std::string& kind) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return drops_.count(kind);
  }
  std::string summary() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return drops_.summary();
  }
  void update() { updater_.force_update(); }

 private:
  void fill(diagnostic_updater::DiagnosticStatusWrapper& stat) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "running");
    DropCounters drops;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      drops = drops_;
    }
    if (drops.total() > 0) {
      stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "running; dropped " + std::to_string(drops.total()) + " inputs");
    }
    if (status_) status_(stat);
    for (const auto& e : drops.entries()) stat.add("dropped_" + e.first, e.second);
  }

  diagnostic_updater::Updater updater_;
  StatusFunction status_;
  double log_period_;
  ros::WallTimer timer_;
  mutable std::mutex mutex_;
  DropCounters drops_;
  std::map<std::string, ros::WallTime> last_log_;
};

}  // namespace rfid_core
