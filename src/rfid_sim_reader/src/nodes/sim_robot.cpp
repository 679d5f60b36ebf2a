// sim_robot: the scenario's robot live. Follows the scenario path (or /cmd_vel with ~use_cmd_vel) and
// publishes /odom + tf odom->base_link, /ground_truth/odom, /amcl_pose + tf map->odom (UHF robots with
// AMCL enabled), /odom_coupling_error (Mecanum) and, unless ~publish_antenna_tfs is false, the static
// base_link->antenna transforms of the scenario.
// Parameters: ~scenario (name|file, required), ~seed (0, [0, 2^31 - 1]), ~use_cmd_vel (false),
// ~publish_antenna_tfs (true); a wrong type or range stops the node naming the parameter (exit code 2).
#include "MessageConversion.h"
#include "rfid_core/ros/ParamCheck.h"
#include "NodeSetup.h"
#include "rfid_sim_reader/SimulatedRobot.h"

#include <geometry_msgs/Twist.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

using namespace rfid_sim_reader;

namespace {

int run(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
  std::uint64_t seed = 0;
  const Scenario scenario = loadScenarioParam(pnh, seed);
  const bool use_cmd_vel = rfid_core::readParam<bool>(pnh, "use_cmd_vel", false);
  const bool publish_antenna_tfs = rfid_core::readParam<bool>(pnh, "publish_antenna_tfs", true);

  ros::Publisher odom_pub = nh.advertise<nav_msgs::Odometry>("odom", 50);
  ros::Publisher truth_pub = nh.advertise<nav_msgs::Odometry>("ground_truth/odom", 50);
  ros::Publisher amcl_pub = nh.advertise<geometry_msgs::PoseWithCovarianceStamped>("amcl_pose", 10, true);
  ros::Publisher coupling_pub;
  if (scenario.mecanum) coupling_pub = nh.advertise<geometry_msgs::Vector3Stamped>("odom_coupling_error", 50);
  tf2_ros::TransformBroadcaster tf;
  tf2_ros::StaticTransformBroadcaster static_tf;

  Twist2 command;
  ros::Subscriber cmd_sub;
  if (use_cmd_vel)
    cmd_sub = nh.subscribe<geometry_msgs::Twist>("cmd_vel", 10, [&](const geometry_msgs::Twist::ConstPtr& m) {
      command = {m->linear.x, m->linear.y, m->angular.z};
    });

  // Wait for a valid clock (simulated time starts at 0 until /clock arrives).
  while (ros::ok() && ros::Time::now().isZero()) ros::Duration(0.01).sleep();
  const double t0 = ros::Time::now().toSec();
  if (publish_antenna_tfs) static_tf.sendTransform(staticAntennaTransforms(scenario, "base_link", t0).transforms);

  SimulatedRobot robot(scenario, seed);
  const double dt = 1.0 / scenario.odom_rate;
  double next_tf = t0;
  auto publish = [&](const RobotStep& s) {
    const OdometrySample& o = s.odometry;
    odom_pub.publish(toOdometry(o, "odom", "base_link"));
    truth_pub.publish(toGroundTruth(o, "map", "base_link"));
    tf.sendTransform(toTransform(o.odom, "odom", "base_link", o.stamp));
    if (scenario.mecanum) coupling_pub.publish(toCouplingError(o, "base_link"));
    if (s.amcl_updated) amcl_pub.publish(toAmclPose(s.amcl, "map"));
    if (s.has_map_to_odom && o.stamp >= next_tf - 1e-9) {
      tf.sendTransform(toTransform(s.map_to_odom, "map", "odom", o.stamp));
      next_tf += 1.0 / scenario.amcl.tf_rate;
    }
  };
  publish(robot.start(t0));
  ROS_INFO("sim_robot: scenario '%s' (%s), seed %lu, %s", scenario.name.c_str(),
           scenario.mecanum ? "mecanum" : "differential drive", static_cast<unsigned long>(seed),
           use_cmd_vel ? "following /cmd_vel" : "following the scenario path");

  // Fixed steps in ROS time: the same motion for a seed whatever the real-time factor.
  double t = t0;
  ros::Rate rate(scenario.odom_rate);
  while (ros::ok()) {
    ros::spinOnce();
    const double now = ros::Time::now().toSec();
    while (t + dt <= now) {
      t += dt;
      publish(robot.step(t, dt, use_cmd_vel ? &command : nullptr));
    }
    if (!use_cmd_vel && robot.pathFinished()) ROS_INFO_ONCE("sim_robot: path finished");
    rate.sleep();
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return rfid_core::runNode(argc, argv, "sim_robot", run);
}
