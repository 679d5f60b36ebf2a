#include "InventoryAdapterNode.h"

#include <rfid_msgs/Inventory.h>

#include <algorithm>

#include "rfid_core/ros/ParameterReading.h"
#include "rfid_sensor_model/InventoryAdapterConfig.h"
#include "rfid_sensor_model/ros/InventoryConversion.h"

namespace rfid_sensor_model {

InventoryAdapterNode::InventoryAdapterNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
  InventoryAdapterConfig config;
  rfid_core::readConfig(pnh, config);
  params_ = config.grouper;
  min_rssi_ = config.min_rssi;
  max_rssi_ = config.max_rssi;
  check_reader_clock_ = config.check_reader_clock;
  const double skew = config.max_clock_skew;
  const int reanchor = config.clock_reanchor_reads;
  const double jump = config.time_jump_tolerance;
  max_reads_before_clock_ = static_cast<std::size_t>(config.max_reads_before_clock);
  const double diagnostics_period = config.diagnostics_period;
  const std::string input = config.input_topic;
  const std::string output = config.output_topic;

  clock_ = std::make_unique<ReaderClockCheck>(skew, reanchor);
  jumps_ = std::make_unique<rfid_core::TimeJumpDetector>(jump);
  grouper_ = std::make_unique<InventoryGrouper>(params_);
  diagnostics_ = std::make_unique<rfid_core::NodeDiagnostics>(
      nh, pnh, params_.reader, "inventory adapter",
      [this](diagnostic_updater::DiagnosticStatusWrapper& s) { fillStatus(s); }, diagnostics_period);
  for (const char* kind : {"malformed_string", "bad_rssi", "unknown_antenna_port", "read_from_past",
                           "read_from_future", "no_clock"}) {
    diagnostics_->declare(kind);
  }
  pub_ = nh.advertise<rfid_msgs::Inventory>(output, 100);
  sub_ = nh.subscribe(input, 1000, &InventoryAdapterNode::onReadString, this);
  // Closes rounds when reads stop; ROS time, so it follows a played bag's clock.
  timer_ = nh.createTimer(ros::Duration(params_.window / 2.0), &InventoryAdapterNode::onTimer, this);
  ROS_INFO_STREAM("inventory_adapter: " << input << " (mercury strings) -> " << output << ", window "
                                        << params_.window << " s, antennas " << params_.antennas.size());
}

void InventoryAdapterNode::onReadString(const std_msgs::String::ConstPtr& msg) {
  MercuryRead r;
  std::string error;
  MercuryReadProblem problem = MercuryReadProblem::kNone;
  if (!parseMercuryRead(msg->data, r, &error, &problem)) {
    diagnostics_->drop(problem == MercuryReadProblem::kBadRssi ? "bad_rssi" : "malformed_string", error);
    return;
  }
  if (!(r.rssi >= min_rssi_ && r.rssi <= max_rssi_)) {
    diagnostics_->drop("bad_rssi", "RSSI " + std::to_string(r.rssi) + " dBm outside [min_rssi, max_rssi]");
    return;
  }
  const double now = ros::Time::now().toSec();
  if (!followClock(now)) {
    if (before_clock_.size() < max_reads_before_clock_) {
      before_clock_.push_back(r);
    } else {
      diagnostics_->drop("no_clock", "ROS time is 0 (use_sim_time without /clock?) and " +
                                         std::to_string(max_reads_before_clock_) + " reads wait already");
    }
    return;
  }
  takeHeldReads(now);
  take(r, now);
}

void InventoryAdapterNode::takeHeldReads(double now) {
  if (before_clock_.empty()) return;
  std::vector<MercuryRead> held;
  held.swap(before_clock_);
  held_before_clock_ += static_cast<long long>(held.size());
  for (const MercuryRead& r : held) take(r, now);
}

void InventoryAdapterNode::take(const MercuryRead& r, double now) {
  TagReadData d;
  if (!toTagRead(r, params_.antennas, now, d)) {
    diagnostics_->drop("unknown_antenna_port", "port " + std::to_string(r.field) + " but only " +
                                                   std::to_string(params_.antennas.size()) + " antenna_frames");
    return;
  }
  if (check_reader_clock_) {
    const ReaderClockCheck::Result c = clock_->check(now, static_cast<double>(r.reader_ms) * 1e-3);
    if (c != ReaderClockCheck::Result::kOk) {
      const bool past = c == ReaderClockCheck::Result::kFromPast;
      diagnostics_->drop(past ? "read_from_past" : "read_from_future",
                         "reader clock " + std::to_string(r.reader_ms) + " ms is " + (past ? "behind" : "ahead of") +
                             " its arrival at " + std::to_string(now) + " s by more than max_clock_skew");
      return;
    }
  }
  std::vector<InventoryRound> rounds;
  grouper_->add(d, rounds);
  ++accepted_;
  publish(rounds);
}

void InventoryAdapterNode::onTimer(const ros::TimerEvent&) {
  const double now = ros::Time::now().toSec();
  if (!followClock(now)) return;
  takeHeldReads(now);
  std::vector<InventoryRound> rounds;
  grouper_->advanceTo(now, rounds);
  publish(rounds);
}

bool InventoryAdapterNode::followClock(double now) {
  const rfid_core::TimeJumpDetector::Result j = jumps_->observe(now);
  if (j == rfid_core::TimeJumpDetector::Result::kInvalid) return false;
  if (j == rfid_core::TimeJumpDetector::Result::kJumpBack) {
    ROS_WARN_STREAM("inventory_adapter: ROS time jumped back to " << now << " s; starting new rounds");
    std::vector<InventoryRound> rounds;
    grouper_->flush(rounds);
    publish(rounds);
    late_before_ += grouper_->lateReads();
    grouper_ = std::make_unique<InventoryGrouper>(params_);
    clock_->reset();
  }
  return true;
}

void InventoryAdapterNode::publish(const std::vector<InventoryRound>& rounds) {
  for (const auto& r : rounds) pub_.publish(toInventoryMsg(r));
  published_ += static_cast<long long>(rounds.size());
}

void InventoryAdapterNode::fillStatus(diagnostic_updater::DiagnosticStatusWrapper& s) {
  s.add("reads_accepted", accepted_);
  s.add("reads_held_before_clock", held_before_clock_);
  s.add("rounds_published", published_);
  s.add("late_reads", late_before_ + grouper_->lateReads());
  s.add("time_jumps", jumps_->jumps());
  s.add("reader_clock_offset_s", clock_->offset());
  s.add("reader_clock_reanchors", clock_->reanchors());
}

}  // namespace rfid_sensor_model
