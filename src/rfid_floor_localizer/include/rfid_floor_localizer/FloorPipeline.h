// The FloorLocalizer behind a stamp-ordered reorder buffer: the one entry point of the node and of the
// offline twin, so that both process their inputs in the same order whatever order they arrive in.
// Why: /odom, /odom_coupling_error and /rfid/floor_reads come over separate connections, so a node sees
// them in an order that depends on transport timing (and on the load of the machine), while the bag's
// stamps fix one order. Every input waits until the newest odometry stamp is `reorder_delay` past it, then
// runs in (stamp, kind, arrival) order with kind coupling < read < odometry: the coupling error and the
// polls of a stamp belong to the odometry step of that stamp. The offline twin feeds the bag in its
// recorded order (the order rosbag play publishes) and calls flush() at the end.
//
// Bad input is refused and reported by kind (dropKinds()), never fatal: zero, negative or non-finite
// stamps, non-finite values, UIDs not on the map, two tags in one poll, inputs that arrive after their place
// in the order was processed (from the past), odometry jumps and repeated odometry stamps, polls before the
// first odometry, and inputs beyond `max_queued` (odometry stopped). Odometry that goes back by more than
// `time_jump_tolerance` (rosbag play --loop, a bag played after a live run) resets the localizer and so all
// three estimators, which then start again from a new global localization.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "rfid_core/ParameterTable.h"
#include "rfid_floor_localizer/FloorLocalizer.h"
#include "rfid_sensor_model/DetectionArea.h"
#include "rfid_core/DropCounters.h"
#include "rfid_core/TimeJumpDetector.h"

namespace rfid_floor_localizer {

struct FloorPipelineParams {
  // How long (s of stamp time, behind the newest odometry) an input waits for inputs stamped before it.
  // Poses come out this much later; 0 processes in arrival order.
  double reorder_delay = 0.1;
  // An odometry stamp this far (s) before the newest one is a jump back in time: reset.
  double time_jump_tolerance = 1.0;
  // Inputs waiting at most; beyond, the oldest is dropped ("queue_overflow").
  int max_queued = 10000;
  void addParameters(rfid_core::ParameterTable& table);
  void validate() const;
};

class FloorPipeline {
 public:
  // kind is one of dropKinds(); detail says what was wrong with this input (for the log).
  using DropCallback = std::function<void(const std::string& kind, const std::string& detail)>;
  // After every odometry step with poses (localizer().estimators()); first: the global localization
  // succeeded at this step.
  using StepCallback = std::function<void(double stamp, bool first)>;
  // After a reset on a jump back in time, from the newest odometry stamp to the one that jumped.
  using ResetCallback = std::function<void(double from, double to)>;

  // `map` must outlive the pipeline.
  FloorPipeline(const FloorMap& map, const rfid_sensor_model::DetectionArea& area,
                const FloorLocalizerParams& localizer = {}, const FloorPipelineParams& params = {});

  // Every kind this pipeline reports, plus the callers' own ("from_future", "malformed"), in report order.
  static const std::vector<std::string>& dropKinds();

  void onDrop(DropCallback f) { on_drop_ = std::move(f); }
  void onStep(StepCallback f) { on_step_ = std::move(f); }
  void onReset(ResetCallback f) { on_reset_ = std::move(f); }

  void addCouplingError(double stamp, double phi_e);
  void addRead(double stamp, const std::vector<std::string>& uids);
  void addOdometry(double stamp, const PoseVector& odom_pose);
  // End of the input (offline twin): processes everything still waiting, in order.
  void flush();
  // Counts (and reports) an input the caller refused itself, e.g. a malformed message.
  void drop(const std::string& kind, const std::string& detail = "", std::uint64_t n = 1);

  const FloorLocalizer& localizer() const { return *localizer_; }
  const rfid_core::DropCounters& drops() const { return drops_; }
  std::size_t queued() const { return queue_.size(); }
  std::uint64_t timeJumps() const { return time_jumps_; }
  const FloorPipelineParams& params() const { return params_; }

 private:
  enum Kind { kCoupling = 0, kRead = 1, kOdometry = 2 };
  struct Input {
    double stamp;
    Kind kind;
    PoseVector pose;
    double value;
    std::vector<std::string> uids;
  };
  bool validStamp(double stamp, const char* what);
  bool late(double stamp, Kind kind, const char* what);
  void enqueue(Input input);
  void release(double horizon);
  void process(const Input& input);
  void restart();

  const FloorMap& map_;
  rfid_sensor_model::DetectionArea area_;
  FloorLocalizerParams localizer_params_;
  FloorPipelineParams params_;
  std::unique_ptr<FloorLocalizer> localizer_;
  std::deque<Input> queue_;  // sorted by (stamp, kind), arrival order among equals
  rfid_core::TimeJumpDetector odometry_time_;
  bool released_any_ = false;
  double released_stamp_ = 0.0;  // key of the last processed input
  Kind released_kind_ = kCoupling;
  bool have_odometry_ = false;
  double newest_odometry_ = 0.0;
  std::uint64_t time_jumps_ = 0;
  rfid_core::DropCounters drops_;
  DropCallback on_drop_;
  StepCallback on_step_;
  ResetCallback on_reset_;
};

}  // namespace rfid_floor_localizer
