// sim_llrp_reader: the scenario's UHF reader served over LLRP (rfid_sim_reader::SimLlrpReader on
// ~bind_address:~port), so that a real LLRP driver (rfid_llrp's llrp_reader) can be run against the
// simulator. The rounds are sim_uhf_reader's (UhfRoundLoop: same start, antennas, draws): they are
// simulated whether or not a client listens, and reported while a client's ROSpec runs, so a client that
// is away loses exactly the rounds of its absence. Scenario antenna i is LLRP port i + 1.
// Parameters: ~scenario, ~world, ~seed as sim_uhf_reader; ~port (5084, [1, 65535]); ~bind_address
// (127.0.0.1); ~impinj (true: manufacturer 25882 with its extensions); ~inventory_topic ("": off; else
// the rounds are also published there as sim_uhf_reader would publish them, for comparisons).
#include "MessageConversion.h"
#include "rfid_core/ros/ParamCheck.h"
#include "NodeSetup.h"
#include "UhfRoundLoop.h"
#include "rfid_sim_reader/SimLlrpReader.h"
#include "rfid_sim_reader/Simulation.h"
#include "rfid_sim_reader/UhfReader.h"

#include <tf2_ros/transform_listener.h>

#include <cmath>

using namespace rfid_sim_reader;

namespace {

int run(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
  std::uint64_t seed = 0;
  const Scenario scenario = loadScenarioParam(pnh, seed);
  if (!scenario.has_uhf) rfid_core::failParam(pnh, "scenario", "scenario '" + scenario.name + "' has no uhf_reader");
  const World world = loadWorldParam(pnh, scenario);
  SimLlrpReaderConfig config;
  config.port = static_cast<std::uint16_t>(rfid_core::readParam<int>(pnh, "port", 5084, 1, 65535));
  config.bind_address = rfid_core::readParamName(pnh, "bind_address", false, "127.0.0.1", "an IPv4 address");
  config.impinj = rfid_core::readParam<bool>(pnh, "impinj", true);
  const std::string topic = rfid_core::readParamName(pnh, "inventory_topic", false, "", "a topic name or empty");
  config.antennas = static_cast<std::uint16_t>(scenario.uhf_antennas.size());
  config.channels_hz = scenario.uhf.channels_hz;
  config.hopping = scenario.uhf.hop_table == "fcc";  // FCC readers report a hop table, ETSI ones fixed channels
  config.max_tx_dbm = std::max(config.min_tx_dbm, scenario.uhf.tx_power_dbm);
  config.firmware = "rfid_sim_reader " + scenario.uhf.model;

  UhfReader reader(scenario.uhf, world, environmentSeed(world, scenario), seed);
  UhfRoundLoop loop(scenario, reader);
  SimLlrpReader server(config, [] { return ros::Time::now().toSec(); });
  try {
    server.listen();
  } catch (const std::runtime_error& e) {
    rfid_core::failParam(pnh, "port", e.what());
  }
  ros::Publisher pub;
  if (!topic.empty()) pub = nh.advertise<rfid_msgs::Inventory>(topic, 20);
  tf2_ros::Buffer tf;
  tf2_ros::TransformListener listener(tf);
  GroundTruthListener truth(nh);
  ROS_INFO("sim_llrp_reader: %s on %s:%u (LLRP), %zu antennas, %zu tags, seed %lu", scenario.uhf.model.c_str(),
           config.bind_address.c_str(), config.port, loop.mounts().size(), world.tags.size(),
           static_cast<unsigned long>(seed));
  ros::Rate rate(200.0);
  bool was_connected = false;
  while (ros::ok()) {
    ros::spinOnce();
    server.spin(0.0);
    rate.sleep();
    if (server.clientConnected() != was_connected) {
      was_connected = server.clientConnected();
      ROS_INFO("sim_llrp_reader: client %s", was_connected ? "connected" : "gone");
    }
    if (!loop.ready(tf, truth)) {
      ROS_WARN_THROTTLE(5.0, "sim_llrp_reader: waiting for tf base_link -> antenna frames and /ground_truth/odom");
      continue;
    }
    loop.run(truth, [&](const SimInventory& inv) {
      if (!topic.empty()) pub.publish(toInventory(inv, scenario.uhf.model, loop.mounts(), "base_link"));
      std::vector<SimLlrpRead> reads;
      reads.reserve(inv.reads.size());
      for (const SimTagRead& r : inv.reads) {
        reads.push_back({r.epc, static_cast<std::uint16_t>(r.antenna + 1), r.rssi_dbm, r.phase_rad, r.frequency_hz,
                         r.stamp});
      }
      server.sendRound(reads, inv.stamp);
    });
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return rfid_core::runNode(argc, argv, "sim_llrp_reader", run);
}
