#include "rfid_tag_mapper/TagMapperPipeline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rfid_tag_mapper {

TagMapperPipeline::TagMapperPipeline(const TagMapperParams& mapper, const TagMapperPipelineParams& params,
                                     std::shared_ptr<const rfid_sensor_model::AntennaModel> model)
    : params_(params),
      queue_(static_cast<std::size_t>(std::max(1, params.queue_size))),
      stamp_jumps_(params.time_jump_tolerance),
      clock_jumps_(params.time_jump_tolerance) {
  if (params_.pose_source != "tf" && params_.pose_source != "amcl") {
    throw std::invalid_argument("pose_source must be tf or amcl, got '" + params_.pose_source + "'");
  }
  mapper_ = std::make_unique<TagMapper>(mapper);
  mapper_->setModel(std::move(model));
}

const std::vector<std::string>& TagMapperPipeline::dropKinds() {
  static const std::vector<std::string> kinds{"malformed_inventory", "queue_overflow", "future_round", "stale_round",
                                              "future_read", "stale_read", "unknown_antenna", "no_pose", "bad_rss"};
  return kinds;
}

void TagMapperPipeline::drop(const std::string& kind, const std::string& detail, std::uint64_t n) const {
  if (on_drop_ && n > 0) on_drop_(kind, detail, n);
}

bool TagMapperPipeline::addRound(rfid_sensor_model::InventoryRound round, double now) {
  const double stamp = round.stamp;
  const double max_future = params_.max_future, max_age = params_.max_age;
  const bool clock_ok = std::isfinite(now) && now > 0.0;
  if (stamp > 0.0 && clock_ok) {
    if (stamp > now + max_future) {
      drop("future_round", "stamp " + std::to_string(stamp) + " is " + std::to_string(stamp - now) +
                               " s ahead of the clock (max_future " + std::to_string(max_future) + ")");
      return false;
    }
    if (max_age > 0.0 && stamp < now - max_age) {
      drop("stale_round", "stamp " + std::to_string(stamp) + " is " + std::to_string(now - stamp) + " s old (max_age " +
                              std::to_string(max_age) + ")");
      return false;
    }
    // Reads with their own stamp: the same limits, read by read (a read without one has the round's).
    std::uint64_t future = 0, stale = 0;
    const auto is_future = [&](double t) { return t > now + max_future; };
    const auto is_stale = [&](double t) { return max_age > 0.0 && t < now - max_age; };
    for (const auto& r : round.reads) {
      future += is_future(r.stamp);
      stale += is_stale(r.stamp);
    }
    if (future + stale > 0) {
      round.reads.erase(std::remove_if(round.reads.begin(), round.reads.end(),
                                       [&](const rfid_sensor_model::TagReadData& r) { return is_future(r.stamp) || is_stale(r.stamp); }),
                        round.reads.end());
      drop("future_read", "read stamps ahead of the clock by more than max_future", future);
      drop("stale_read", "read stamps older than max_age", stale);
    }
  }
  // Stamps going back while the clock does not (readers with unsynchronised clocks, a delayed reader) are
  // counted but reset nothing: tf still holds the poses of those stamps, and clearing it would cost the
  // poses of every following round. A clock going back resets (observeClock); rounds too old are stale above.
  if (stamp > 0.0 && stamp_jumps_.observe(stamp) == rfid_core::TimeJumpDetector::Result::kJumpBack) {
    ++stamp_jumps_count_;
  }
  const std::uint64_t overflow = queue_.push(std::move(round));
  drop("queue_overflow", "more than queue_size = " + std::to_string(params_.queue_size) + " rounds wait; dropped the oldest",
       overflow);
  return true;
}

void TagMapperPipeline::observeClock(double now, double wall_now) {
  if (now != last_clock_) {
    last_clock_ = now;
    last_clock_change_wall_ = wall_now;
  }
  const auto r = clock_jumps_.observe(now);
  clock_valid_ = r != rfid_core::TimeJumpDetector::Result::kInvalid;
  if (r == rfid_core::TimeJumpDetector::Result::kJumpBack) {
    ++clock_jumps_count_;
    queue_.pushReset("the clock jumped back to " + std::to_string(now));
  }
}

bool TagMapperPipeline::readyToProcess(const QueuedRound& item, bool forced, double wall_now, bool poses_ready) const {
  // Rounds before a time jump, before a flush (save_map, shutdown) or at the end of a bag do not wait for
  // poses any longer: they are processed now (what has no pose is counted), not lost.
  if (forced || item.reset || clockStalled(wall_now)) return true;
  return (clock_valid_ && last_clock_ - item.round.stamp > params_.tf_wait) || poses_ready;
}

bool TagMapperPipeline::addAmcl(double stamp, const Eigen::Isometry3d& map_base) {
  if (poses_.amclJumpsBack(stamp)) return true;
  poses_.addAmcl(stamp, map_base);
  return false;
}

bool TagMapperPipeline::addOdometry(double stamp, const Eigen::Isometry3d& odom_base) {
  if (poses_.odometryJumpsBack(stamp)) return true;
  poses_.addOdometry(stamp, odom_base);
  return false;
}

bool TagMapperPipeline::posesReady(const rfid_sensor_model::InventoryRound& round,
                                   const std::function<bool(const std::string& frame, double stamp)>& tf_ready) const {
  // AMCL updates only after the robot moved 0.2 m or turned 30 degrees, so a round cannot always wait for
  // one after it: amcl_latency of odometry time bounds the wait.
  if (amcl()) {
    return poses_.covers(round.stamp) &&
           (poses_.amclReached(round.stamp) || poses_.covers(round.stamp + params_.amcl_latency));
  }
  for (const auto& frame : round.antennas) {
    if (!tf_ready(frame, round.stamp)) return false;
  }
  return true;
}

std::optional<Eigen::Isometry3d> TagMapperPipeline::antennaPose(const std::string& frame, double stamp,
                                                                const TfLookup& tf) const {
  if (!amcl()) return tf(params_.map_frame, frame, stamp);
  const auto base = poses_.basePose(stamp);
  if (!base) return std::nullopt;
  const auto mount = tf(params_.base_frame, frame, 0.0);  // static: the newest
  if (!mount) return std::nullopt;
  return *base * *mount;
}

TagMapper::PoseLookup TagMapperPipeline::odometryPoses(const TfLookup& tf) const {
  if (params_.odom_frame.empty() || mapper_->params().observation == ObservationModel::kRss) return {};
  if (!amcl()) {
    return [this, tf](const std::string& frame, double stamp) { return tf(params_.odom_frame, frame, stamp); };
  }
  return [this, tf](const std::string& frame, double stamp) -> std::optional<Eigen::Isometry3d> {
    const auto odom = poses_.odometryPose(stamp);
    if (!odom) return std::nullopt;
    const auto mount = tf(params_.base_frame, frame, 0.0);
    if (!mount) return std::nullopt;
    return *odom * *mount;
  };
}

std::vector<std::string> TagMapperPipeline::process(const rfid_sensor_model::InventoryRound& round,
                                                    const TagMapper::PoseLookup& poses,
                                                    const TagMapper::PoseLookup& odometry_poses) {
  newest_stamp_ = std::max(newest_stamp_, round.stamp);
  const RoundStatus s = mapper_->processRound(round, poses, odometry_poses);
  drop("unknown_antenna", "reads from antennas without a model", s.unknown_antenna);
  drop("no_pose", "reads without an antenna pose near their stamp", s.no_pose);
  drop("bad_rss", "reads with RSS outside [rss_min, rss_max] or infinite", s.bad_rss);
  return mapper_->takeEvents();
}

}  // namespace rfid_tag_mapper
