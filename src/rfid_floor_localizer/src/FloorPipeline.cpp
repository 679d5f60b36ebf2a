#include "rfid_floor_localizer/FloorPipeline.h"

#include <cmath>
#include <iterator>
#include <sstream>
#include <stdexcept>

namespace rfid_floor_localizer {
namespace {

std::string number(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ",") + x;
  return s;
}

}  // namespace

void FloorPipelineParams::addParameters(rfid_core::ParameterTable& t) {
  t.add("reorder_delay", reorder_delay, 0.0, 10.0, "s; inputs are put in stamp order this long (0: arrival order)");
  t.add("time_jump_tolerance", time_jump_tolerance, 1e-3, 3600.0, "s; stamps going back by more restart the localizer");
  t.add("max_queued", max_queued, 1, 10000000, "inputs waiting at most; beyond, the oldest is dropped (queue_overflow)");
}

void FloorPipelineParams::validate() const {
  FloorPipelineParams copy = *this;
  rfid_core::ParameterTable t("floor pipeline");
  copy.addParameters(t);
  t.validate();
}

const std::vector<std::string>& FloorPipeline::dropKinds() {
  static const std::vector<std::string> kinds = {
      "unknown_uid",  "multi_tag_read",        "odometry_jump", "odometry_out_of_order", "nan",
      "bad_stamp",    "from_future",           "from_past",     "before_localization",   "malformed",
      "queue_overflow"};
  return kinds;
}

FloorPipeline::FloorPipeline(const FloorMap& map, const rfid_sensor_model::DetectionArea& area,
                             const FloorLocalizerParams& localizer, const FloorPipelineParams& params)
    : map_(map),
      area_(area),
      localizer_params_(localizer),
      params_((params.validate(), params)),
      localizer_(std::make_unique<FloorLocalizer>(map_, area_, localizer_params_)),
      odometry_time_(params.time_jump_tolerance) {
  for (const auto& k : dropKinds()) drops_.declare(k);
}

void FloorPipeline::drop(const std::string& kind, const std::string& detail, std::uint64_t n) {
  drops_.add(kind, n);
  if (on_drop_) on_drop_(kind, detail);
}

bool FloorPipeline::validStamp(double stamp, const char* what) {
  if (std::isfinite(stamp) && stamp > 0.0) return true;
  // Sim time before the first /clock stamps everything 0: no place in time, so no place in the order.
  drop("bad_stamp", std::string(what) + " stamped " + number(stamp));
  return false;
}

bool FloorPipeline::late(double stamp, Kind kind, const char* what) {
  if (!released_any_) return false;
  if (stamp > released_stamp_ || (stamp == released_stamp_ && kind >= released_kind_)) return false;
  drop("from_past", std::string(what) + " stamped " + number(stamp) + " arrived after " + number(released_stamp_) +
                        " was processed (more than reorder_delay late)");
  return true;
}

void FloorPipeline::addCouplingError(double stamp, double phi_e) {
  if (!validStamp(stamp, "coupling error")) return;
  if (!std::isfinite(phi_e)) {
    drop("nan", "coupling error " + number(phi_e) + " at " + number(stamp));
    return;
  }
  if (late(stamp, kCoupling, "coupling error")) return;
  enqueue({stamp, kCoupling, PoseVector::Zero(), phi_e, {}});
}

void FloorPipeline::addRead(double stamp, const std::vector<std::string>& uids) {
  if (!validStamp(stamp, "floor read")) return;
  // What the read says is checked before where it belongs in time: a bad read is reported as bad even when
  // it also comes late.
  const FloorReadCheck check = checkFloorRead(map_, uids);
  if (check.unknown > 0) drop("unknown_uid", "not on the floor map: " + join(uids), check.unknown);
  if (check.multi) {
    drop("multi_tag_read", std::to_string(uids.size()) + " tags in one poll (impossible on the grid): " + join(uids));
  }
  if (!check.use) return;
  if (late(stamp, kRead, "floor read")) return;
  enqueue({stamp, kRead, PoseVector::Zero(), 0.0, uids});
}

void FloorPipeline::addOdometry(double stamp, const PoseVector& odom_pose) {
  if (!validStamp(stamp, "odometry")) return;
  if (!odom_pose.allFinite()) {
    drop("nan", "odometry pose not finite at " + number(stamp));
    return;
  }
  if (odometry_time_.observe(stamp) == rfid_core::TimeJumpDetector::Result::kJumpBack) {
    const double from = newest_odometry_;
    restart();
    ++time_jumps_;
    odometry_time_.observe(stamp);
    if (on_reset_) on_reset_(from, stamp);
  }
  if (late(stamp, kOdometry, "odometry")) return;
  enqueue({stamp, kOdometry, odom_pose, 0.0, {}});
  if (!have_odometry_ || stamp > newest_odometry_) newest_odometry_ = stamp;
  have_odometry_ = true;
  release(newest_odometry_ - params_.reorder_delay);
}

void FloorPipeline::flush() { release(std::numeric_limits<double>::infinity()); }

void FloorPipeline::enqueue(Input input) {
  // Inputs arrive almost in order: the walk from the back is short.
  auto it = queue_.end();
  while (it != queue_.begin()) {
    const Input& p = *std::prev(it);
    if (p.stamp < input.stamp || (p.stamp == input.stamp && p.kind <= input.kind)) break;
    --it;
  }
  queue_.insert(it, std::move(input));
  while (queue_.size() > static_cast<std::size_t>(params_.max_queued)) {
    drop("queue_overflow", "more than " + std::to_string(params_.max_queued) +
                               " inputs waiting for odometry: the oldest dropped");
    queue_.pop_front();
  }
}

void FloorPipeline::release(double horizon) {
  while (!queue_.empty() && queue_.front().stamp <= horizon) {
    const Input input = std::move(queue_.front());
    queue_.pop_front();
    released_any_ = true;
    released_stamp_ = input.stamp;
    released_kind_ = input.kind;
    process(input);
  }
}

void FloorPipeline::process(const Input& input) {
  FloorLocalizer& loc = *localizer_;
  if (input.kind == kCoupling) {
    loc.addCouplingError(input.stamp, input.value);
    return;
  }
  if (input.kind == kRead) {
    loc.addRead(input.stamp, input.uids);
    return;
  }
  const FloorLocalizerCounters before = loc.counters();
  const bool was_localized = loc.localized();
  const bool stepped = loc.addOdometry(input.stamp, input.pose);
  const FloorLocalizerCounters& after = loc.counters();
  if (after.odometry_jumps > before.odometry_jumps) {
    drop("odometry_jump", "increment over max_translation_step / max_rotation_step at " + number(input.stamp) +
                              " (the polls of this step dropped with it)");
  }
  if (after.odometry_out_of_order > before.odometry_out_of_order) {
    drop("odometry_out_of_order", "odometry stamp " + number(input.stamp) + " repeated");
  }
  if (after.polls_before_odometry > before.polls_before_odometry) {
    drop("before_localization", "polls before the first odometry (no pose to go with)",
         after.polls_before_odometry - before.polls_before_odometry);
  }
  if (stepped && loc.localized() && on_step_) on_step_(input.stamp, !was_localized);
}

void FloorPipeline::restart() {
  queue_.clear();
  localizer_ = std::make_unique<FloorLocalizer>(map_, area_, localizer_params_);
  odometry_time_.reset();
  released_any_ = false;
  have_odometry_ = false;
  newest_odometry_ = 0.0;
}

}  // namespace rfid_floor_localizer
