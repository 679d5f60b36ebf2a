// inventory_adapter: turns a driver's stream of single reads into rfid_msgs/Inventory rounds (doc/CONTRACTS.md)
// by a time window. Input format "mercury": std_msgs/String "<f>:<EPC>:<RSSI>:<phase deg>:<freq kHz>:<tsH>:<tsL>"
// (LibMercuryRFID and other Mercury API drivers). Reads are stamped with the ROS time of arrival (the
// strings carry no header; with `rosbag play --clock` that is the recording's time).
//
// Every refused read is counted per kind on /diagnostics (rfid_core::NodeDiagnostics): malformed_string, bad_rssi
// (NaN or outside [min_rssi, max_rssi]), unknown_antenna_port, read_from_past / read_from_future (the
// read's reader clock disagrees with its arrival time, ReaderClockCheck), no_clock (ROS time 0 and the
// buffer of max_reads_before_clock full). Under `rosbag play --clock` a read can reach the adapter before
// the first /clock does (the two topics travel on different connections, so their order is not kept):
// such reads are held and taken, stamped with the first valid ROS time, as soon as the clock runs, rather
// than lost. ROS time jumping back (a bag replayed or looped) closes the open round and
// starts the windows anew instead of sorting new reads into an old round.
//
// Parameters (private, defaults and ranges in config/inventory_adapter.yaml and the package README).
#include <ros/ros.h>
#include <rfid_msgs/Inventory.h>
#include <std_msgs/String.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "rfid_sensor_model/InventoryGrouper.h"
#include "rfid_sensor_model/MercuryReadParser.h"
#include "rfid_sensor_model/ReaderClockCheck.h"
#include "rfid_core/TimeJumpDetector.h"
#include "rfid_sensor_model/ros/InventoryConversion.h"
#include "rfid_core/ros/NodeDiagnostics.h"
#include "rfid_core/ros/ParameterReading.h"
#include "rfid_sensor_model/InventoryAdapterConfig.h"

using namespace rfid_sensor_model;

namespace {

class InventoryAdapter {
 public:
  InventoryAdapter(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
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
        [this](diagnostic_updater::DiagnosticStatusWrapper& s) { status(s); }, diagnostics_period);
    for (const char* kind : {"malformed_string", "bad_rssi", "unknown_antenna_port", "read_from_past",
                             "read_from_future", "no_clock"}) {
      diagnostics_->declare(kind);
    }
    pub_ = nh.advertise<rfid_msgs::Inventory>(output, 100);
    sub_ = nh.subscribe(input, 1000, &InventoryAdapter::onString, this);
    // Closes rounds when reads stop; ROS time, so it follows a played bag's clock.
    timer_ = nh.createTimer(ros::Duration(params_.window / 2.0), &InventoryAdapter::onTimer, this);
    ROS_INFO_STREAM("inventory_adapter: " << input << " (mercury strings) -> " << output << ", window "
                                          << params_.window << " s, antennas " << params_.antennas.size());
  }

 private:
  void onString(const std_msgs::String::ConstPtr& msg) {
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

  // Reads that came before the first /clock, in their order of arrival, stamped with the first valid time.
  void takeHeldReads(double now) {
    if (before_clock_.empty()) return;
    std::vector<MercuryRead> held;
    held.swap(before_clock_);
    held_before_clock_ += static_cast<long long>(held.size());
    for (const MercuryRead& r : held) take(r, now);
  }

  void take(const MercuryRead& r, double now) {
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

  void onTimer(const ros::TimerEvent&) {
    const double now = ros::Time::now().toSec();
    if (!followClock(now)) return;
    takeHeldReads(now);
    std::vector<InventoryRound> rounds;
    grouper_->advanceTo(now, rounds);
    publish(rounds);
  }

  // False while ROS time is invalid. On a jump back the open round is published and the windows restart
  // at the next read, and the reader clock is anchored anew.
  bool followClock(double now) {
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

  void publish(const std::vector<InventoryRound>& rounds) {
    for (const auto& r : rounds) pub_.publish(toInventoryMsg(r));
    published_ += static_cast<long long>(rounds.size());
  }

  void status(diagnostic_updater::DiagnosticStatusWrapper& s) {
    s.add("reads_accepted", accepted_);
    s.add("reads_held_before_clock", held_before_clock_);
    s.add("rounds_published", published_);
    s.add("late_reads", late_before_ + grouper_->lateReads());
    s.add("time_jumps", jumps_->jumps());
    s.add("reader_clock_offset_s", clock_->offset());
    s.add("reader_clock_reanchors", clock_->reanchors());
  }

  InventoryGrouperParams params_;
  double min_rssi_ = -150.0, max_rssi_ = 30.0;
  bool check_reader_clock_ = true;
  std::size_t max_reads_before_clock_ = 1000;
  std::vector<MercuryRead> before_clock_;
  long long held_before_clock_ = 0;
  std::unique_ptr<ReaderClockCheck> clock_;
  std::unique_ptr<rfid_core::TimeJumpDetector> jumps_;
  std::unique_ptr<InventoryGrouper> grouper_;
  std::unique_ptr<rfid_core::NodeDiagnostics> diagnostics_;
  ros::Publisher pub_;
  ros::Subscriber sub_;
  ros::Timer timer_;
  long long accepted_ = 0, published_ = 0, late_before_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  InventoryAdapterConfig defaults;
  if (rfid_core::printParametersIfAsked(argc, argv, defaults.table())) return 0;
  return rfid_core::runNode(argc, argv, "inventory_adapter", [](ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    InventoryAdapter adapter(nh, pnh);
    ros::spin();
    return 0;
  });
}
