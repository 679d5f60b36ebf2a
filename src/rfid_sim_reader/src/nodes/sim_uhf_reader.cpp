// sim_uhf_reader: the scenario's UHF reader live. Antenna mounts come from tf (base_link -> antenna
// frame); the physics uses the true pose from /ground_truth/odom (never AMCL's). Publishes one
// rfid_msgs/Inventory per round on /rfid/inventory with the reader's round timing.
// Parameters: ~scenario (name|file, required), ~world (name|file, default: the scenario's), ~seed (0,
// [0, 2^31 - 1]); a wrong type, range or refused file stops the node naming the parameter (exit code 2).
#include "MessageConversion.h"
#include "rfid_core/ros/ParamCheck.h"
#include "NodeSetup.h"
#include "UhfRoundLoop.h"
#include "rfid_sim_reader/Simulation.h"
#include "rfid_sim_reader/UhfReader.h"

#include <tf2_ros/transform_listener.h>

using namespace rfid_sim_reader;

namespace {

int run(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
  std::uint64_t seed = 0;
  const Scenario scenario = loadScenarioParam(pnh, seed);
  if (!scenario.has_uhf) rfid_core::failParam(pnh, "scenario", "scenario '" + scenario.name + "' has no uhf_reader");
  const World world = loadWorldParam(pnh, scenario);
  UhfReader reader(scenario.uhf, world, environmentSeed(world, scenario), seed);
  ros::Publisher pub = nh.advertise<rfid_msgs::Inventory>("rfid/inventory", 20);
  tf2_ros::Buffer tf;
  tf2_ros::TransformListener listener(tf);
  GroundTruthListener truth(nh);

  UhfRoundLoop rounds(scenario, reader);  // frames from the scenario, poses from tf
  ROS_INFO("sim_uhf_reader: %s, %zu antennas, %zu tags, seed %lu", scenario.uhf.model.c_str(),
           rounds.mounts().size(), world.tags.size(), static_cast<unsigned long>(seed));
  ros::Rate rate(200.0);
  while (ros::ok()) {
    ros::spinOnce();
    rate.sleep();
    if (!rounds.ready(tf, truth)) {
      ROS_WARN_THROTTLE(5.0, "sim_uhf_reader: waiting for tf base_link -> antenna frames and the true pose");
      continue;
    }
    rounds.run(truth, [&](const SimInventory& inv) {
      pub.publish(toInventory(inv, scenario.uhf.model, rounds.mounts(), "base_link"));
    });
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return rfid_core::runNode(argc, argv, "sim_uhf_reader", run);
}
