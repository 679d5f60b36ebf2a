#include "SimRobotNode.h"

#include "MessageConversion.h"
#include "NodeSetup.h"
#include "rfid_core/ros/ParamCheck.h"
#include "rfid_core/ros/ParameterReading.h"

namespace rfid_sim_reader {

SimRobotNode::SimRobotNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
  // One table: the run (as generate_dataset's flags) and the robot's own options.
  SimRunConfig run;
  rfid_core::ParameterTable table("sim_robot");
  run.addParameters(table);
  table.add("use_cmd_vel", use_cmd_vel_, "follow /cmd_vel instead of the scenario's path");
  table.add("publish_antenna_tfs", publish_antenna_tfs_, "publish the static base_link -> antenna transforms");
  rfid_core::readParameters(pnh, table);
  seed_ = run.seed;
  scenario_ = loadScenarioParam(pnh, run);

  odom_pub_ = nh.advertise<nav_msgs::Odometry>("odom", 50);
  truth_pub_ = nh.advertise<nav_msgs::Odometry>("ground_truth/odom", 50);
  amcl_pub_ = nh.advertise<geometry_msgs::PoseWithCovarianceStamped>("amcl_pose", 10, true);
  if (scenario_.mecanum) coupling_pub_ = nh.advertise<geometry_msgs::Vector3Stamped>("odom_coupling_error", 50);
  if (use_cmd_vel_) cmd_sub_ = nh.subscribe("cmd_vel", 10, &SimRobotNode::onCmdVel, this);
}

void SimRobotNode::onCmdVel(const geometry_msgs::Twist::ConstPtr& m) { command_ = {m->linear.x, m->linear.y, m->angular.z}; }

void SimRobotNode::publishStep(const RobotStep& s) {
  const OdometrySample& o = s.odometry;
  odom_pub_.publish(toOdometry(o, "odom", "base_link"));
  truth_pub_.publish(toGroundTruth(o, "map", "base_link"));
  tf_.sendTransform(toTransform(o.odom, "odom", "base_link", o.stamp));
  if (scenario_.mecanum) coupling_pub_.publish(toCouplingError(o, "base_link"));
  if (s.amcl_updated) amcl_pub_.publish(toAmclPose(s.amcl, "map"));
  if (s.has_map_to_odom && o.stamp >= next_tf_ - 1e-9) {
    tf_.sendTransform(toTransform(s.map_to_odom, "map", "odom", o.stamp));
    next_tf_ += 1.0 / scenario_.amcl.tf_rate;
  }
}

int SimRobotNode::run() {
  // Wait for a valid clock (simulated time starts at 0 until /clock arrives).
  while (ros::ok() && ros::Time::now().isZero()) ros::Duration(0.01).sleep();
  const double t0 = ros::Time::now().toSec();
  if (publish_antenna_tfs_) static_tf_.sendTransform(staticAntennaTransforms(scenario_, "base_link", t0).transforms);

  SimulatedRobot robot(scenario_, seed_);
  const double dt = 1.0 / scenario_.odom_rate;
  next_tf_ = t0;
  publishStep(robot.start(t0));
  ROS_INFO("sim_robot: scenario '%s' (%s), seed %lu, %s", scenario_.name.c_str(),
           scenario_.mecanum ? "mecanum" : "differential drive", static_cast<unsigned long>(seed_),
           use_cmd_vel_ ? "following /cmd_vel" : "following the scenario path");

  // Fixed steps in ROS time: the same motion for a seed whatever the real-time factor.
  double t = t0;
  ros::Rate rate(scenario_.odom_rate);
  while (ros::ok()) {
    ros::spinOnce();
    const double now = ros::Time::now().toSec();
    while (t + dt <= now) {
      t += dt;
      publishStep(robot.step(t, dt, use_cmd_vel_ ? &command_ : nullptr));
    }
    if (!use_cmd_vel_ && robot.pathFinished()) ROS_INFO_ONCE("sim_robot: path finished");
    rate.sleep();
  }
  return 0;
}

}  // namespace rfid_sim_reader
