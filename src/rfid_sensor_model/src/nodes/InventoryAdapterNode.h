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
#pragma once

#include <ros/ros.h>
#include <std_msgs/String.h>

#include <memory>
#include <vector>

#include "rfid_core/TimeJumpDetector.h"
#include "rfid_core/ros/NodeDiagnostics.h"
#include "rfid_sensor_model/InventoryGrouper.h"
#include "rfid_sensor_model/MercuryReadParser.h"
#include "rfid_sensor_model/ReaderClockCheck.h"

namespace rfid_sensor_model {

class InventoryAdapterNode {
 public:
  InventoryAdapterNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);

 private:
  void onReadString(const std_msgs::String::ConstPtr& msg);
  // Closes rounds when reads stop.
  void onTimer(const ros::TimerEvent&);
  // Reads that came before the first /clock, in their order of arrival, stamped with the first valid time.
  void takeHeldReads(double now);
  void take(const MercuryRead& r, double now);
  // False while ROS time is invalid. On a jump back the open round is published and the windows restart
  // at the next read, and the reader clock is anchored anew.
  bool followClock(double now);
  void publish(const std::vector<InventoryRound>& rounds);
  void fillStatus(diagnostic_updater::DiagnosticStatusWrapper& s);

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

}  // namespace rfid_sensor_model
