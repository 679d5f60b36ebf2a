// inventory_adapter: turns a driver's stream of single reads into rfid_msgs/Inventory rounds (doc/CONTRACTS.md)
// by a time window. Input format "mercury": std_msgs/String "<f>:<EPC>:<RSSI>:<phase deg>:<freq kHz>:<tsH>:<tsL>"
// (LibMercuryRFID and other Mercury API drivers). Reads are stamped with the ROS time of arrival (the
// strings carry no header; with `rosbag play --clock` that is the recording's time).
//
// Every refused read is counted per kind on /diagnostics (NodeDiagnostics): malformed_string, bad_rssi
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
#include "rfid_sensor_model/TimeJumpDetector.h"
#include "rfid_sensor_model/ros/InventoryConversion.h"
#include "rfid_sensor_model/ros/NodeDiagnostics.h"
#include "rfid_sensor_model/ros/ParamCheck.h"

using namespace rfid_sensor_model;

namespace {

std::string nonEmpty(const ros::NodeHandle& pnh, const std::string& name, const std::string& default_value) {
  const std::string value = readParam<std::string>(pnh, name, default_value);
  if (value.empty()) failParam(pnh, name, "must not be empty");
  return value;
}

class InventoryAdapter {
 public:
  InventoryAdapter(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    readParamChoice(pnh, "format", "mercury", {"mercury"});
    params_.window = readParam<double>(pnh, "window", 0.5, 0.001, 3600.0);
    params_.base_frame = nonEmpty(pnh, "base_frame", "base_link");
    params_.reader = nonEmpty(pnh, "reader", "thingmagic_mercury");
    params_.antennas = readParam<std::vector<std::string>>(pnh, "antenna_frames", {"rfid_antenna"});
    if (params_.antennas.empty()) failParam(pnh, "antenna_frames", "must name at least one antenna frame");
    for (std::size_t i = 0; i < params_.antennas.size(); ++i) {
      const std::string& a = params_.antennas[i];
      if (a.empty()) failParam(pnh, "antenna_frames", "must not contain an empty frame name");
      if (std::find(params_.antennas.begin(), params_.antennas.begin() + i, a) != params_.antennas.begin() + i) {
        failParam(pnh, "antenna_frames", "names '" + a + "' twice");
      }
    }
    params_.emit_empty_rounds = readParam<bool>(pnh, "emit_empty_rounds", false);
    params_.max_empty_rounds = readParam<int>(pnh, "max_empty_rounds", 1000, 0, 1000000);
    min_rssi_ = readParam<double>(pnh, "min_rssi", -150.0, -300.0, 100.0);
    max_rssi_ = readParam<double>(pnh, "max_rssi", 30.0, -300.0, 100.0);
    if (!(max_rssi_ > min_rssi_)) failParam(pnh, "max_rssi", "must be greater than min_rssi");
    check_reader_clock_ = readParam<bool>(pnh, "check_reader_clock", true);
    const double skew = readParam<double>(pnh, "max_clock_skew", 5.0, 0.001, 1e6);
    const int reanchor = readParam<int>(pnh, "clock_reanchor_reads", 20, 1, 1000000);
    const double jump = readParam<double>(pnh, "time_jump_tolerance", 1.0, 0.0, 3600.0);
    max_reads_before_clock_ = static_cast<std::size_t>(
        readParam<int>(pnh, "max_reads_before_clock", 1000, 0, 1000000));
    const double diagnostics_period = readParam<double>(pnh, "diagnostics_period", 1.0, 0.1, 60.0);
    const std::string input = nonEmpty(pnh, "input_topic", "/rfid/rfid_detect");
    const std::string output = nonEmpty(pnh, "output_topic", "/rfid/inventory");

    clock_ = std::make_unique<ReaderClockCheck>(skew, reanchor);
    jumps_ = std::make_unique<TimeJumpDetector>(jump);
    grouper_ = std::make_unique<InventoryGrouper>(params_);
    diagnostics_ = std::make_unique<NodeDiagnostics>(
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
    const TimeJumpDetector::Result j = jumps_->observe(now);
    if (j == TimeJumpDetector::Result::kInvalid) return false;
    if (j == TimeJumpDetector::Result::kJumpBack) {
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
  std::unique_ptr<TimeJumpDetector> jumps_;
  std::unique_ptr<InventoryGrouper> grouper_;
  std::unique_ptr<NodeDiagnostics> diagnostics_;
  ros::Publisher pub_;
  ros::Subscriber sub_;
  ros::Timer timer_;
  long long accepted_ = 0, published_ = 0, late_before_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "inventory_adapter");
  ros::NodeHandle nh, pnh("~");
  try {
    InventoryAdapter adapter(nh, pnh);
    ros::spin();
  } catch (const ParamError&) {
    return 2;
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("inventory_adapter: " << e.what());
    return 1;
  }
  return 0;
}
