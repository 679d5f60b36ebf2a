// sim_hf_reader: the scenario's HF floor reader live. The antenna mount comes from tf (base_link ->
// rfid_antenna_floor); the physics uses the true pose from /ground_truth/odom. Publishes one
// rfid_msgs/Inventory per poll on /rfid/floor_reads (0 or 1 read), stamped when the host receives it.
// Parameters: ~scenario (name|file, required), ~world (name|file, default: the scenario's), ~seed (0,
// [0, 2^31 - 1]); a wrong type, range or refused file stops the node naming the parameter (exit code 2).
#include "MessageConversion.h"
#include "rfid_core/ros/ParamCheck.h"
#include "NodeSetup.h"
#include "rfid_sim_reader/HfReader.h"
#include "rfid_sim_reader/Simulation.h"

#include <tf2_ros/transform_listener.h>

#include <deque>

using namespace rfid_sim_reader;

namespace {

int run(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
  std::uint64_t seed = 0;
  const Scenario scenario = loadScenarioParam(pnh, seed);
  if (!scenario.has_hf) rfid_core::failParam(pnh, "scenario", "scenario '" + scenario.name + "' has no hf_reader");
  const World world = loadWorldParam(pnh, scenario);
  HfReader reader(scenario.hf, world, environmentSeed(world, scenario), seed);
  ros::Publisher pub = nh.advertise<rfid_msgs::Inventory>("rfid/floor_reads", 50);
  tf2_ros::Buffer tf;
  tf2_ros::TransformListener listener(tf);
  GroundTruthListener truth(nh);
  AntennaMount mount = scenario.hf_antenna;
  bool have_mount = false;
  double next_poll = -1.0;
  std::deque<SimFloorRead> pending;  // sampled, not yet arrived at the host
  ros::Rate rate(500.0);
  while (ros::ok()) {
    ros::spinOnce();
    rate.sleep();
    if (!have_mount) have_mount = lookupMount(tf, "base_link", mount.frame, mount.pose);
    if (!have_mount) {
      ROS_WARN_THROTTLE(5.0, "sim_hf_reader: waiting for tf base_link -> %s", mount.frame.c_str());
      continue;
    }
    if (!truth.ready()) continue;
    if (next_poll < 0.0) next_poll = truth.history().newest();
    while (truth.history().newest() >= next_poll) {
      const SimFloorRead r = reader.poll(next_poll, truth.history().at(next_poll).isometry() * mount.pose,
                                         truth.history().at(next_poll - scenario.hf.read_time_s).isometry() * mount.pose);
      pending.push_back(r);
      if (r.duplicate) {
        SimFloorRead copy = r;
        copy.stamp += 0.001;
        pending.push_back(copy);
      }
      next_poll += scenario.hf.poll_period_s;
    }
    const double now = ros::Time::now().toSec();
    while (!pending.empty() && pending.front().stamp <= now) {
      pub.publish(toFloorReads(pending.front(), scenario.hf.model, mount.frame, "base_link"));
      pending.pop_front();
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return rfid_core::runNode(argc, argv, "sim_hf_reader", run);
}
