// sim_uhf_reader: the scenario's UHF reader live. Antenna mounts come from tf (base_link -> antenna
// frame); the physics uses the true pose from /ground_truth/odom (never AMCL's). Publishes one
// rfid_msgs/Inventory per round on /rfid/inventory with the reader's round timing.
// Parameters: ~scenario (name|file, required), ~world (name|file, default: the scenario's), ~seed (0,
// [0, 2^31 - 1]); a wrong type, range or refused file stops the node naming the parameter (exit code 2).
#include "MessageConversion.h"
#include "NodeParams.h"
#include "NodeSetup.h"
#include "rfid_sim_reader/Simulation.h"
#include "rfid_sim_reader/UhfReader.h"

#include <tf2_ros/transform_listener.h>

using namespace rfid_sim_reader;

namespace {

int run(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
  std::uint64_t seed = 0;
  const Scenario scenario = loadScenarioParam(pnh, seed);
  if (!scenario.has_uhf) failNodeParam(pnh, "scenario", "scenario '" + scenario.name + "' has no uhf_reader");
  const World world = loadWorldParam(pnh, scenario);
  UhfReader reader(scenario.uhf, world, environmentSeed(world, scenario), seed);
  ros::Publisher pub = nh.advertise<rfid_msgs::Inventory>("/rfid/inventory", 20);
  tf2_ros::Buffer tf;
  tf2_ros::TransformListener listener(tf);
  GroundTruthListener truth(nh);

  std::vector<AntennaMount> mounts = scenario.uhf_antennas;  // frames from the scenario, poses from tf
  std::vector<bool> have(mounts.size(), false);
  std::vector<int> order;
  for (std::size_t i = 0; i < mounts.size(); ++i) order.push_back(static_cast<int>(i));
  const double max_round = mounts.size() * (scenario.uhf.dwell_time_s + scenario.uhf.timing_jitter_s +
                                             scenario.uhf.antenna_switch_s) + scenario.uhf.round_overhead_s;
  double next_start = -1.0;
  ROS_INFO("sim_uhf_reader: %s, %zu antennas, %zu tags, seed %lu", scenario.uhf.model.c_str(), mounts.size(),
           world.tags.size(), static_cast<unsigned long>(seed));
  ros::Rate rate(200.0);
  while (ros::ok()) {
    ros::spinOnce();
    rate.sleep();
    bool all = true;
    for (std::size_t i = 0; i < mounts.size(); ++i) {
      if (!have[i]) have[i] = lookupMount(tf, "base_link", mounts[i].frame, mounts[i].pose);
      all = all && have[i];
    }
    if (!all) {
      ROS_WARN_THROTTLE(5.0, "sim_uhf_reader: waiting for tf base_link -> antenna frames");
      continue;
    }
    if (!truth.ready()) continue;
    if (next_start < 0.0) next_start = truth.history().newest();
    // A round is simulated once the true poses of its whole duration are known, and published then.
    while (truth.history().newest() >= next_start + max_round) {
      const SimInventory inv = reader.inventoryRound(next_start, order, [&](int a, double t) {
        return truth.history().at(t).isometry() * mounts[static_cast<std::size_t>(a)].pose;
      });
      pub.publish(toInventory(inv, scenario.uhf.model, mounts, "base_link"));
      next_start = inv.stamp;
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return rfid_sim_reader::runSimNode(argc, argv, "sim_uhf_reader", run);
}
