// The TagMapper behind the node's intake: the one entry point of the node and of the offline twin
// (map_tags), so that both refuse, queue, wait and compose poses alike.
//
//   addRound     a round, with the clock at its arrival: rounds (and reads) stamped more than max_future
//                ahead of the clock or more than max_age behind it are dropped; stamps going back are
//                counted; then the bounded queue (RoundQueue: the oldest round goes when it is full).
//   observeClock the clock, regularly: a jump back queues a reset marker (pose buffers are cleared once the
//                rounds before it are processed); a clock standing still (bag ended, paused) is noticed.
//   take / readyToProcess / process
//                the worker's side: a round is processed once its poses are there, once the clock is tf_wait
//                past its stamp, once the clock stands still, or at once before a reset or a flush.
//   addAmcl / addOdometry / antennaPose
//                pose_source amcl: map -> antenna = AMCL∘odometry at the stamp (AmclOdometryPoses) times the
//                static base -> antenna transform; pose_source tf: the caller's tf lookup map -> antenna.
//
// Not synchronised, in three groups of state the node guards with its own locks (and the offline twin,
// single-threaded, not at all): the intake (addRound, observeClock, take, the queue, the clock watch), the
// poses (addAmcl, addOdometry, posesReady, antennaPose, clearPoses) and the map (process, mapper()).
// Thread plumbing (which thread calls what, waiting, waking) stays in the node.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <rfid_sensor_model/AntennaModel.h>
#include <rfid_sensor_model/InventoryRound.h>
#include <rfid_core/TimeJumpDetector.h>

#include "rfid_tag_mapper/AmclOdometryPoses.h"
#include "rfid_tag_mapper/RoundQueue.h"
#include "rfid_tag_mapper/TagMapper.h"

namespace rfid_tag_mapper {

// Defaults and ranges: the parameter table (TagMapperParameters.cpp, config/tag_mapper.yaml).
struct TagMapperPipelineParams {
  std::string pose_source = "tf";     // "tf": tf map -> antenna; "amcl": /amcl_pose + /odom + static tf
  std::string map_frame = "map";
  std::string base_frame = "base_link";
  // Phase modes: the odometry frame whose motion between two reads gives a phase pair's baseline
  // ("" = the map poses). tf: tf odom_frame -> antenna; amcl: the /odom buffer times the static mount.
  std::string odom_frame = "odom";
  double tf_wait = 0.5;               // s of clock time a round waits for its poses
  // s, pose_source amcl: a round waits until odometry is this far past its stamp, so that an AMCL update
  // stamped before the round but arriving after the odometry that covers it (AMCL's processing time, or a
  // slower connection) is used. 0: as soon as odometry reaches the stamp.
  double amcl_latency = 0.0;
  int queue_size = 200;               // rounds waiting at most
  double max_future = 5.0;            // s ahead of the clock
  double max_age = 60.0;              // s behind the clock; 0 = off
  double time_jump_tolerance = 1.0;   // s back that count as a jump
  double stalled_clock_wait = 1.0;    // s (wall) of a clock standing still before waiting rounds go on
};

class TagMapperPipeline {
 public:
  // kind is one of dropKinds(); n inputs of that kind; detail says what was wrong (for the log).
  using DropCallback = std::function<void(const std::string& kind, const std::string& detail, std::uint64_t n)>;
  // A tf lookup target <- source at a stamp (0: the latest), or nothing.
  using TfLookup = std::function<std::optional<Eigen::Isometry3d>(const std::string& target, const std::string& source,
                                                                  double stamp)>;

  TagMapperPipeline(const TagMapperParams& mapper, const TagMapperPipelineParams& params,
                    std::shared_ptr<const rfid_sensor_model::AntennaModel> model);

  static const std::vector<std::string>& dropKinds();
  void onDrop(DropCallback f) { on_drop_ = std::move(f); }
  void drop(const std::string& kind, const std::string& detail, std::uint64_t n = 1) const;
  const TagMapperPipelineParams& params() const { return params_; }
  bool amcl() const { return params_.pose_source == "amcl"; }

  // --- intake ---
  // `now`: the clock at arrival (s; 0 or not finite: no clock yet, nothing is filtered by age). A round
  // with a zero stamp is malformed (refused by the caller's conversion). Returns false if dropped.
  bool addRound(rfid_sensor_model::InventoryRound round, double now);
  // The clock as the worker sees it, with the wall time (s) of the observation.
  void observeClock(double now, double wall_now);
  std::optional<QueuedRound> take() { return queue_.pop(); }
  RoundQueue& queue() { return queue_; }
  const RoundQueue& queue() const { return queue_; }
  bool clockValid() const { return clock_valid_; }
  bool clockStalled(double wall_now) const { return wall_now - last_clock_change_wall_ > params_.stalled_clock_wait; }
  double clock() const { return last_clock_; }
  long long clockJumps() const { return clock_jumps_count_; }
  long long stampJumps() const { return stamp_jumps_count_; }
  // Whether the round can be processed now: `forced` (queue().mustProcessNow), the clock stands still, the
  // clock is tf_wait past the round's stamp, or `poses_ready` (posesReady()).
  bool readyToProcess(const QueuedRound& item, bool forced, double wall_now, bool poses_ready) const;

  // --- poses ---
  // Both return true when the stamp jumped back against the buffer (nothing added: the caller resets the
  // pose buffers, and its tf buffer, then adds again).
  bool addAmcl(double stamp, const Eigen::Isometry3d& map_base);
  bool addOdometry(double stamp, const Eigen::Isometry3d& odom_base);
  // amcl: odometry reached the round's stamp, and an AMCL update at or after it arrived or odometry reached
  // the stamp + amcl_latency; tf: `tf_ready(frame, stamp)` for every antenna of the round.
  bool posesReady(const rfid_sensor_model::InventoryRound& round,
                  const std::function<bool(const std::string& frame, double stamp)>& tf_ready) const;
  std::optional<Eigen::Isometry3d> antennaPose(const std::string& frame, double stamp, const TfLookup& tf) const;
  // odom_frame -> antenna at the stamp (tf, or pose_source amcl: the /odom buffer times the static mount): the
  // baselines of phase pairs. An empty function when odom_frame is "" or the observation is rss.
  TagMapper::PoseLookup odometryPoses(const TfLookup& tf) const;
  void clearPoses() { poses_.clear(); }

  // --- map ---
  // Runs the round through the mapper with `poses`; reports unknown_antenna, no_pose and bad_rss drops.
  // Returns the mapper's events (collapsed, expanded, moved tags) of this round.
  std::vector<std::string> process(const rfid_sensor_model::InventoryRound& round, const TagMapper::PoseLookup& poses,
                                   const TagMapper::PoseLookup& odometry_poses = {});
  // After a reset: the published map's stamp starts again.
  void resetStamp() { newest_stamp_ = 0.0; }
  double newestStamp() const { return newest_stamp_; }
  TagMapper& mapper() { return *mapper_; }
  const TagMapper& mapper() const { return *mapper_; }

 private:
  TagMapperPipelineParams params_;
  std::unique_ptr<TagMapper> mapper_;
  DropCallback on_drop_;
  // intake
  RoundQueue queue_;
  rfid_core::TimeJumpDetector stamp_jumps_, clock_jumps_;
  long long stamp_jumps_count_ = 0, clock_jumps_count_ = 0;
  double last_clock_ = -1.0, last_clock_change_wall_ = 0.0;
  bool clock_valid_ = false;
  // poses
  AmclOdometryPoses poses_;
  // map
  double newest_stamp_ = 0.0;
};

}  // namespace rfid_tag_mapper
