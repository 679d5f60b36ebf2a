// The filter fed as the node and the offline twin feed it: odometry messages and inventory rounds in
// arrival order. One filter step per inventory round, at the round's stamp, with the odometry increment
// since the previous round. A round waits until odometry covers its stamp (messages cross on the wire);
// bad input is absorbed and counted, never thrown: rounds out of order or before any odometry are
// dropped, empty rounds are prediction-only steps, reads from unknown antennas are dropped.
#pragma once

#include <cstddef>
#include <deque>
#include <set>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "rfid_sensor_model/FingerprintModel.h"
#include "rfid_sensor_model/InventoryRound.h"
#include "rfid_trajectory_pf/FingerprintBuilder.h"
#include "rfid_trajectory_pf/OdometryTracker.h"
#include "rfid_trajectory_pf/TrajectoryFilter.h"

namespace rfid_trajectory_pf {

// Which trajectory the estimator reports (node Path, offline twin output).
enum class TrajectoryEstimate {
  kBest,      // the most likely particle's trajectory (the paper)
  kMean,      // the weighted mean pose after each step (filtering: a later closure does not move it)
  kSmoothed,  // the weighted mean of the particles' whole trajectories (smoothing: it does)
};
// "best", "mean", "smoothed"; throws std::invalid_argument naming `estimate`.
TrajectoryEstimate parseTrajectoryEstimate(const std::string& name);
std::string trajectoryEstimateName(TrajectoryEstimate e);

struct TrajectoryEstimatorParams {
  TrajectoryFilterParams filter;
  // Take motion.rot_per_rot, rot_per_trans, trans_per_trans and trans_per_rot from the fingerprint model's
  // odometry_noise (learned from the training run's odometry against its truth) when the model file has
  // one; false, or a model without it: the values of filter.motion.
  bool motion_from_model = true;
  // Default smoothed: held-out office runs (doc/RESULTS.md, "Issue 18"); kBest = the paper.
  TrajectoryEstimate estimate = TrajectoryEstimate::kSmoothed;
  OdometryTrackerParams odometry;
  std::vector<std::string> antennas;  // accepted antenna frames; empty = all queried ones
  // A round whose stamp odometry has not reached yet is processed with the newest odometry once a later
  // round is this much (s) newer: odometry stopped, the filter must go on.
  double odometry_wait = 2.0;
  // λ of Vorst & Zell Fig. 7: adds N(0, (λ·|Δθ|)²) to the rotation of each odometry increment before the
  // filter sees it, and widens the filter's rotational noise to hypot(rot_per_rot, λ)·|Δθ| to match.
  double rot_noise_scale = 0.0;
  // Rounds waiting for odometry at most; beyond that the oldest is dropped (counted as queue overflow), so
  // a node whose odometry stopped cannot grow without bound.
  int max_pending = 1000;
  // Factor (>= 1; 0 = off) by which the mean number of tag/antenna pairs per round may differ from the
  // model's training rounds (FingerprintModelInfo::keys_per_round) before fingerprintDensity() reports a
  // mismatch. The model maps absolute EQU to distance: with rounds 1.6× smaller than in training, close
  // revisits read as ~0.8 m instead of ~0.25 m apart (doc/RESULTS.md, "Tag density").
  double density_tolerance = 1.5;
  void addParameters(rfid_core::ParameterTable& table);
  // Throws std::invalid_argument naming the parameter, its value and the allowed range.
  void validate() const;
};

// Rounds seen against the rounds the fingerprint model was learned from.
struct FingerprintDensity {
  static constexpr std::size_t kMinFingerprints = 50;  // no verdict on fewer rounds
  double keys_per_round = 0.0;        // mean over the non-empty rounds so far (0 before the first)
  double model_keys_per_round = 0.0;  // 0 = the model file does not say
  std::size_t fingerprints = 0;
  // max(ratio, 1 / ratio) of the two means; 0 when either is unknown
  double factor = 0.0;
  // factor > density_tolerance after kMinFingerprints rounds (never when the tolerance is 0 or unknown)
  bool mismatch = false;
  // One line for logs and diagnostics, e.g. "27.4 tag/antenna pairs per round, the model was learned on 45.1".
  std::string describe() const;
};

struct EstimatorCounters {
  std::size_t inventories = 0;
  std::size_t inventories_out_of_order = 0;  // dropped
  std::size_t inventories_empty = 0;         // prediction-only steps
  std::size_t inventories_no_odometry = 0;   // dropped: before any odometry
  std::size_t inventories_stale_odometry = 0;  // processed with the newest (older) odometry
  std::size_t inventories_queue_overflow = 0;  // dropped: more than max_pending rounds waiting
  std::size_t inventories_discarded_at_restart = 0;  // waiting rounds thrown away by restart()
  std::size_t reads_unknown_antenna = 0;     // dropped reads
  std::size_t restarts = 0;
  std::size_t fingerprints = 0;      // non-empty rounds the filter was given
  std::size_t fingerprint_keys = 0;  // tag/antenna pairs in them
  std::size_t steps = 0;
  std::size_t corrections = 0;
  std::size_t resamplings = 0;
};

class TrajectoryEstimator {
 public:
  TrajectoryEstimator(std::shared_ptr<const rfid_sensor_model::FingerprintModel> model,
                      const TrajectoryEstimatorParams& params);

  void addOdometry(double stamp, const Pose2& pose);
  void addInventory(const rfid_sensor_model::InventoryRound& round);
  // Runs the filter over every round that can be processed now (all of them if `flush`); returns the
  // reports of the steps taken, in order.
  std::vector<StepReport> process(bool flush = false);

  // Starts over as if newly constructed (same parameters and seed), keeping the counters: for time
  // running backwards (rosbag play --loop, /clock reset), where the old trajectory and the buffered
  // odometry would otherwise refuse every new message as out of order. The next odometry message is x_0.
  void restart();

  // The mount of antenna `frame` in the base frame (from tf), for the filter's heading cue; kept over
  // restart(). hasAntennaMount: whether it was set, so callers look each antenna up once.
  void setAntennaMount(const std::string& frame, const AntennaMount& mount);
  bool hasAntennaMount(const std::string& frame) const { return mounted_.count(frame) > 0; }

  bool started() const { return started_; }
  std::size_t pendingRounds() const { return pending_.size(); }
  const TrajectoryFilter& filter() const { return filter_; }
  const OdometryTracker& odometry() const { return odometry_; }
  // The odometry tracker's counters summed over every restart.
  OdometryCounters odometryCounters() const;
  // Odometry pose (jump-corrected) at the last step: map→odom = best pose ⊕ inverse(this).
  const Pose2& lastOdometryPose() const { return last_odom_pose_; }
  // The trajectory of params.estimate (kMean: as recorded after each step; kSmoothed: computed now, cost
  // the distinct tree nodes alive).
  std::vector<StampedPose2D> trajectory() const { return trajectory(params_.estimate); }
  std::vector<StampedPose2D> trajectory(TrajectoryEstimate kind) const;
  // The motion noise the filter uses (after motion_from_model and rot_noise_scale).
  const OdometryMotionParams& motionParams() const { return filter_.params().motion; }
  // Odometry poses at every step (the dead-reckoning baseline at the same stamps as the estimate).
  const std::vector<StampedPose2D>& odometryTrajectory() const { return odometry_trajectory_; }
  EstimatorCounters counters() const;
  FingerprintDensity fingerprintDensity() const;

 private:
  void stepWith(const rfid_sensor_model::InventoryRound& round, const Pose2& odom_pose,
                std::vector<StepReport>& reports);

  TrajectoryEstimatorParams params_;
  std::shared_ptr<const rfid_sensor_model::FingerprintModel> model_;
  TrajectoryFilter filter_;
  OdometryTracker odometry_;
  FingerprintBuilder builder_;
  std::deque<rfid_sensor_model::InventoryRound> pending_;
  std::set<std::string> mounted_;
  std::mt19937_64 corruption_rng_;
  bool started_ = false;
  double last_step_stamp_ = 0.0;
  Pose2 last_odom_pose_;
  std::vector<StampedPose2D> odometry_trajectory_;
  std::vector<StampedPose2D> mean_trajectory_;
  EstimatorCounters counters_;
  // What the filter, the tracker and the builder counted before the last restart (they start from 0).
  std::size_t corrections_before_ = 0, resamplings_before_ = 0;
  OdometryCounters odometry_before_;
};

}  // namespace rfid_trajectory_pf
