// llrp_reader: an LLRP reader (Impinj Speedway / R420 / R700, Zebra FX, ...) as rfid_msgs/Inventory rounds.
// The protocol, the session and the reconnection are the ROS-free rfid_llrp::LlrpClient, run on its own
// thread; this node reads the parameters, maps reader time to ROS time (rfid_sensor_model's
// ReaderClockCheck: the usual arrival - reader time offset, re-anchored after a reboot), names the antennas
// and publishes. Every refusal of the reader and every dropped round or read is counted on /diagnostics.
#pragma once

#include <ros/ros.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "InventoryFromRound.h"
#include "rfid_core/ros/NodeDiagnostics.h"
#include "rfid_llrp/LlrpClient.h"
#include "rfid_llrp/LlrpTypes.h"
#include "rfid_sensor_model/ReaderClockCheck.h"

namespace rfid_llrp {

class LlrpReaderNode {
 public:
  LlrpReaderNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);
  // Stops the client's thread, which ends the reader's session (STOP_ROSPEC, DELETE_ROSPEC, CLOSE_CONNECTION).
  ~LlrpReaderNode();

 private:
  // A finished round from the client's thread, `arrival` its ROS time of arrival.
  void onRound(Round&& r, double arrival);
  void fillStatus(diagnostic_updater::DiagnosticStatusWrapper& s);

  LlrpClientConfig config_;
  std::vector<AntennaFrame> antennas_;
  std::string base_frame_, reader_;
  bool reader_clock_ = false;
  std::atomic<float> tx_power_{std::nanf("")};
  std::atomic<bool> impinj_{false};
  std::unique_ptr<rfid_sensor_model::ReaderClockCheck> clock_check_;
  std::unique_ptr<rfid_core::NodeDiagnostics> diagnostics_;
  ros::Publisher pub_;
  std::unique_ptr<LlrpClient> client_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::mutex mutex_;
  bool after_reconnect_ = false, have_last_ = false;
  double last_end_ = 0.0, period_ = 0.0;
  std::uint64_t lost_rounds_ = 0;
  std::string last_refusal_;
  std::atomic<std::uint64_t> published_{0}, reads_{0};

};

}  // namespace rfid_llrp
