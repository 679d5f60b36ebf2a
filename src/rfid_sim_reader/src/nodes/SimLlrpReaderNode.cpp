#include "SimLlrpReaderNode.h"

#include "MessageConversion.h"
#include "rfid_core/ros/ParamCheck.h"
#include "rfid_core/ros/ParameterReading.h"
#include "rfid_sim_reader/Simulation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace rfid_sim_reader {

namespace {

// One table: the run (as generate_dataset's flags) and the LLRP server's options.
SimRunConfig readParameters(ros::NodeHandle& pnh, SimLlrpReaderConfig& config, std::string& topic) {
  SimRunConfig run;
  int port = config.port;
  rfid_core::ParameterTable table("sim_llrp_reader");
  run.addParameters(table);
  table.add("port", port, 1, 65535, "LLRP TCP port (5084 is the standard's)");
  table.addText("bind_address", config.bind_address, false, "IPv4 address the server listens on");
  table.add("impinj", config.impinj, "answer Impinj's extensions (Speedway-like) or not (a plain LLRP reader)");
  table.addText("inventory_topic", topic, true, "also publish the rounds here (\"\" = off)");
  rfid_core::readParameters(pnh, table);
  config.port = static_cast<std::uint16_t>(port);
  return run;
}

}  // namespace

SimLlrpReaderNode::SimLlrpReaderNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
    : run_(readParameters(pnh, config_, topic_)), in_(nh, pnh, run_, SimReaderInputs::Reader::kUhf) {
  config_.antennas = static_cast<std::uint16_t>(in_.scenario.uhf_antennas.size());
  config_.channels_hz = in_.scenario.uhf.channels_hz;
  config_.hopping = in_.scenario.uhf.hop_table == "fcc";  // FCC readers report a hop table, ETSI ones fixed channels
  config_.max_tx_dbm = std::max(config_.min_tx_dbm, in_.scenario.uhf.tx_power_dbm);
  config_.firmware = "rfid_sim_reader " + in_.scenario.uhf.model;

  reader_ = std::make_unique<UhfReader>(in_.scenario.uhf, in_.world, environmentSeed(in_.world, in_.scenario), in_.seed);
  loop_ = std::make_unique<UhfRoundLoop>(in_.scenario, *reader_);
  server_ = std::make_unique<SimLlrpReader>(config_, [] { return ros::Time::now().toSec(); });
  try {
    server_->listen();
  } catch (const std::runtime_error& e) {
    rfid_core::failParam(pnh, "port", e.what());
  }
  if (!topic_.empty()) pub_ = nh.advertise<rfid_msgs::Inventory>(topic_, 20);
  ROS_INFO("sim_llrp_reader: %s on %s:%u (LLRP), %zu antennas, %zu tags, seed %lu", in_.scenario.uhf.model.c_str(),
           config_.bind_address.c_str(), config_.port, loop_->mounts().size(), in_.world.tags.size(),
           static_cast<unsigned long>(in_.seed));
}

int SimLlrpReaderNode::run() {
  ros::Rate rate(200.0);
  bool was_connected = false;
  while (ros::ok()) {
    ros::spinOnce();
    server_->spin(0.0);
    rate.sleep();
    if (server_->clientConnected() != was_connected) {
      was_connected = server_->clientConnected();
      ROS_INFO("sim_llrp_reader: client %s", was_connected ? "connected" : "gone");
    }
    if (!loop_->ready(in_.tf, in_.truth)) {
      ROS_WARN_THROTTLE(5.0, "sim_llrp_reader: waiting for tf base_link -> antenna frames and /ground_truth/odom");
      continue;
    }
    loop_->run(in_.truth, [&](const SimInventory& inv) {
      if (!topic_.empty()) pub_.publish(toInventory(inv, in_.scenario.uhf.model, loop_->mounts(), "base_link"));
      std::vector<SimLlrpRead> reads;
      reads.reserve(inv.reads.size());
      for (const SimTagRead& r : inv.reads) {
        reads.push_back({r.epc, static_cast<std::uint16_t>(r.antenna + 1), r.rssi_dbm, r.phase_rad, r.frequency_hz,
                         r.stamp});
      }
      server_->sendRound(reads, inv.stamp);
    });
  }
  return 0;
}

}  // namespace rfid_sim_reader
