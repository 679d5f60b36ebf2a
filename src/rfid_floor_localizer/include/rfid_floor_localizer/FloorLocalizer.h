// The three estimators side by side on one stream of odometry and floor reads: what the node and the
// offline twin share. Turns odometry poses into increments u (robot frame of the previous pose), attaches
// the reader polls that ended since the previous odometry message to the next step, runs the global
// localization until it succeeds, then steps every estimator. Bad input is counted, never fatal:
// unknown UIDs, two tags in one read (impossible on the grid: the read is dropped), odometry that jumps
// or goes back in time (the increment is dropped), reads before the global localization (used by it only).
#pragma once

#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "rfid_floor_localizer/FloorEstimator.h"
#include "rfid_floor_localizer/FloorMap.h"
#include "rfid_floor_localizer/GlobalLocalization.h"
#include "rfid_floor_localizer/Mcpf.h"
#include "rfid_floor_localizer/Qefir.h"
#include "rfid_floor_localizer/Qekf.h"

namespace rfid_floor_localizer {

struct FloorLocalizerParams {
  // Any of "mcpf", "qekf", "qefir", in the order they are reported.
  std::vector<std::string> estimators = {"mcpf", "qekf", "qefir"};
  MecanumMotionParams motion;
  FloorMeasurementParams measurement;
  McpfParams mcpf;
  QefirParams qefir;
  GlobalLocalizationParams global;
  // Odometry increments larger than this in one message are jumps (m, rad), not motion.
  double max_translation_step = 0.5;  // m
  double max_rotation_step = 1.0;     // rad
  void addParameters(rfid_core::ParameterTable& table);
  void validate() const;
};

struct FloorLocalizerCounters {
  std::size_t odometry_messages = 0;
  std::size_t steps = 0;               // estimator steps since the global localization
  std::size_t odometry_jumps = 0;      // increments over max_translation_step / max_rotation_step
  std::size_t odometry_out_of_order = 0;  // stamp not after the previous one
  std::size_t reads = 0;               // polls
  std::size_t tag_reads = 0;           // polls with one known tag
  std::size_t unknown_uids = 0;        // UIDs not on the floor map
  std::size_t multi_tag_reads = 0;     // polls with two or more tags (dropped)
  std::size_t reads_before_localization = 0;  // tag polls consumed by the global localization
  std::size_t polls_before_odometry = 0;      // polls that ended before the first odometry (no pose: dropped)
  std::size_t global_localizations = 0;
};

// What a poll's UIDs mean on this floor (one rule for FloorLocalizer::addRead and FloorPipeline).
struct FloorReadCheck {
  const FloorTag* tag = nullptr;  // the one known tag; nullptr: no tag (or refused)
  std::size_t unknown = 0;        // UIDs not on the map
  bool multi = false;             // two or more UIDs: impossible on the grid, the poll is refused
  bool use = true;                // false: refused (multi), or only unknown UIDs (as if not polled)
};
FloorReadCheck checkFloorRead(const FloorMap& map, const std::vector<std::string>& uids);

class FloorLocalizer {
 public:
  // `map` must outlive the localizer.
  FloorLocalizer(const FloorMap& map, const rfid_sensor_model::DetectionArea& area,
                 const FloorLocalizerParams& params = {});

  // Cumulative Mecanum coupling error φ_e (rad) at `stamp` (topic /odom_coupling_error). Optional.
  void addCouplingError(double stamp, double phi_e);
  // One reader poll that ended at `stamp` with these UIDs (0 or 1 expected).
  void addRead(double stamp, const std::vector<std::string>& uids);
  // Robot pose in the odom frame at `stamp`. Returns true when the estimators stepped (or started).
  bool addOdometry(double stamp, const PoseVector& odom_pose);

  bool localized() const { return global_.localized(); }
  const std::vector<std::unique_ptr<FloorEstimator>>& estimators() const { return estimators_; }
  // nullptr if not running.
  const FloorEstimator* estimator(const std::string& name) const;
  // map -> odom implied by an estimator's pose at the last odometry message.
  PoseVector mapFromOdom(const FloorEstimator& estimator) const;
  double lastStamp() const { return last_stamp_; }
  const PoseVector& lastOdometryPose() const { return last_odom_; }
  const FloorLocalizerCounters& counters() const { return counters_; }
  const GlobalLocalization& globalLocalization() const { return global_; }
  const FloorMeasurementModel& measurementModel() const { return measurement_; }
  const FloorLocalizerParams& params() const { return params_; }

 private:
  struct Poll {
    double stamp;
    const FloorTag* tag;  // nullptr: polled, no tag
  };
  static constexpr std::size_t kMaxPendingPolls = 1000;
  double couplingAt(double stamp);
  void dropPollsUpTo(double stamp);

  const FloorMap& map_;
  FloorLocalizerParams params_;
  MecanumMotionModel motion_;
  FloorMeasurementModel measurement_;
  GlobalLocalization global_;
  std::vector<std::unique_ptr<FloorEstimator>> estimators_;
  std::deque<Poll> pending_;
  std::deque<std::pair<double, double>> coupling_;
  double last_coupling_ = 0.0;
  bool have_odom_ = false;
  double last_stamp_ = 0.0;
  PoseVector last_odom_ = PoseVector::Zero();
  FloorLocalizerCounters counters_;
};

}  // namespace rfid_floor_localizer
