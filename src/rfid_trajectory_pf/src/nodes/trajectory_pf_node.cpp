// ROS node around TrajectoryEstimator: /odom and /rfid/inventory in; the most likely particle's trajectory
// (nav_msgs/Path), the particles (PoseArray), the current pose with covariance and optionally tf map→odom
// out. Time comes from message headers only, so rosbag play --clock and the offline twin agree.
#include <ros/ros.h>
#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <rfid_msgs/Inventory.h>
#include <tf2_ros/transform_broadcaster.h>

#include <cmath>
#include <memory>

#include "rfid_sensor_model/FingerprintModelFile.h"
#include "rfid_sensor_model/ros/ParamCheck.h"
#include "rfid_trajectory_pf/TrajectoryEstimator.h"
#include "rfid_trajectory_pf/ros/InventoryIntake.h"

namespace {

using rfid_sensor_model::readParam;
using rfid_trajectory_pf::Pose2D;

geometry_msgs::Quaternion yawQuaternion(double yaw) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(0.5 * yaw);
  q.w = std::cos(0.5 * yaw);
  return q;
}

geometry_msgs::Pose toPose(const Pose2D& p) {
  geometry_msgs::Pose out;
  out.position.x = p.x;
  out.position.y = p.y;
  out.orientation = yawQuaternion(p.theta);
  return out;
}

double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

class TrajectoryPfNode {
 public:
  TrajectoryPfNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    rfid_trajectory_pf::TrajectoryEstimatorParams p;
    auto& f = p.filter;
    f.particles = readParam(pnh, "particles", f.particles, 1, 10000000);
    f.e_min = readParam(pnh, "e_min", f.e_min, 1, 10000);
    f.s_max = readParam(pnh, "s_max", f.s_max, 1, 10000);
    f.resample_threshold = readParam(pnh, "resample_threshold", f.resample_threshold, 0.0, 1.0);
    f.candidate_min_age = readParam(pnh, "candidate_min_age", f.candidate_min_age, 0.0, 1e9);
    f.oblivion_age = readParam(pnh, "oblivion_age", f.oblivion_age, 0.0, 1e12);
    f.seed = static_cast<std::uint64_t>(readParam(pnh, "seed", 1, 0, 2147483647));
    auto& m = f.motion;
    m.rot_per_rot = readParam(pnh, "motion/rot_per_rot", m.rot_per_rot, 0.0, 10.0);
    m.rot_per_trans = readParam(pnh, "motion/rot_per_trans", m.rot_per_trans, 0.0, 10.0);
    m.trans_per_trans = readParam(pnh, "motion/trans_per_trans", m.trans_per_trans, 0.0, 10.0);
    m.trans_per_rot = readParam(pnh, "motion/trans_per_rot", m.trans_per_rot, 0.0, 10.0);
    m.min_rot_std = readParam(pnh, "motion/min_rot_std", m.min_rot_std, 0.0, 1.0);
    m.min_trans_std = readParam(pnh, "motion/min_trans_std", m.min_trans_std, 0.0, 1.0);
    auto& o = p.odometry;
    o.max_gap = readParam(pnh, "odometry/max_gap", o.max_gap, 1e-3, 1e6);
    o.max_speed = readParam(pnh, "odometry/max_speed", o.max_speed, 1e-3, 1e3);
    o.max_turn_rate = readParam(pnh, "odometry/max_turn_rate", o.max_turn_rate, 1e-3, 1e3);
    o.horizon = readParam(pnh, "odometry/horizon", o.horizon, 1.0, 1e9);
    p.odometry_wait = readParam(pnh, "odometry_wait", p.odometry_wait, 0.0, 1e6);
    p.rot_noise_scale = readParam(pnh, "rot_noise_scale", p.rot_noise_scale, 0.0, 10.0);
    p.antennas = readParam(pnh, "antennas", std::vector<std::string>{});
    map_frame_ = readParam<std::string>(pnh, "map_frame", "map");
    odom_frame_ = readParam<std::string>(pnh, "odom_frame", "odom");
    publish_tf_ = readParam(pnh, "publish_tf", false);
    publish_particles_ = readParam(pnh, "publish_particles", true);
    path_every_ = readParam(pnh, "path_every", 1, 1, 1000000);
    const std::string model_path = readParam<std::string>(pnh, "model", "");
    if (model_path.empty()) rfid_sensor_model::failParam(pnh, "model", "is required (a fingerprint model file)");
    std::shared_ptr<rfid_sensor_model::FingerprintModel> model;
    try {
      model = std::make_shared<rfid_sensor_model::FingerprintModel>(rfid_sensor_model::loadFingerprintModel(model_path));
    } catch (const std::exception& e) {
      rfid_sensor_model::failParam(pnh, "model", e.what());
    }
    try {
      estimator_ = std::make_unique<rfid_trajectory_pf::TrajectoryEstimator>(model, p);
    } catch (const std::invalid_argument& e) {  // names the parameter and its range
      ROS_FATAL_STREAM(e.what());
      throw;
    }
    path_pub_ = nh.advertise<nav_msgs::Path>("rfid/trajectory", 1, true);
    particles_pub_ = nh.advertise<geometry_msgs::PoseArray>("rfid/trajectory_particles", 1);
    pose_pub_ = nh.advertise<geometry_msgs::PoseWithCovarianceStamped>("rfid/trajectory_pose", 10);
    odom_sub_ = nh.subscribe("odom", 1000, &TrajectoryPfNode::onOdometry, this);
    inventory_sub_ = nh.subscribe("rfid/inventory", 1000, &TrajectoryPfNode::onInventory, this);
    report_timer_ = nh.createWallTimer(ros::WallDuration(30.0), [this](const ros::WallTimerEvent&) { report(); });
    ROS_INFO("rfid_trajectory_pf: %d particles, e_min %d, s_max %d, model %s", f.particles, f.e_min, f.s_max,
             model_path.c_str());
  }

  ~TrajectoryPfNode() { report(); }

 private:
  void onOdometry(const nav_msgs::Odometry::ConstPtr& msg) {
    const auto& pose = msg->pose.pose;
    estimator_->addOdometry(msg->header.stamp.toSec(), {pose.position.x, pose.position.y, yawOf(pose.orientation)});
    if (base_frame_.empty() && !msg->child_frame_id.empty()) base_frame_ = msg->child_frame_id;
    process();
  }

  void onInventory(const rfid_msgs::Inventory::ConstPtr& msg) {
    rfid_sensor_model::InventoryRound round;
    std::string error;
    if (!rfid_trajectory_pf::intakeInventory(*msg, round, intake_, &error)) {
      ROS_WARN_THROTTLE(10.0, "rfid_trajectory_pf: dropping invalid inventory (%s)", error.c_str());
      return;
    }
    estimator_->addInventory(round);
    process();
  }

  void process() {
    const auto reports = estimator_->process();
    if (reports.empty()) return;
    steps_ += reports.size();
    const auto& filter = estimator_->filter();
    const ros::Time stamp(filter.lastStamp());
    const Pose2D best = filter.particlePose(filter.bestParticle());

    if (steps_ - last_path_step_ >= static_cast<std::size_t>(path_every_) || last_path_step_ == 0) {
      nav_msgs::Path path;
      path.header.stamp = stamp;
      path.header.frame_id = map_frame_;
      for (const auto& s : filter.bestTrajectory()) {
        geometry_msgs::PoseStamped ps;
        ps.header.stamp = ros::Time(s.stamp);
        ps.header.frame_id = map_frame_;
        ps.pose = toPose(s.pose);
        path.poses.push_back(ps);
      }
      path_pub_.publish(path);
      last_path_step_ = steps_;
    }
    if (publish_particles_ && particles_pub_.getNumSubscribers() > 0) {
      geometry_msgs::PoseArray array;
      array.header.stamp = stamp;
      array.header.frame_id = map_frame_;
      for (int i = 0; i < filter.particleCount(); ++i) array.poses.push_back(toPose(filter.particlePose(i)));
      particles_pub_.publish(array);
    }
    geometry_msgs::PoseWithCovarianceStamped pose;
    pose.header.stamp = stamp;
    pose.header.frame_id = map_frame_;
    Pose2D mean;
    double cov[9];
    filter.meanAndCovariance(mean, cov);
    pose.pose.pose = toPose(best);
    // (x, y, θ) covariance into the 6×6 (x, y, z, roll, pitch, yaw) layout.
    const int idx[3] = {0, 1, 5};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) pose.pose.covariance[6 * idx[r] + idx[c]] = cov[3 * r + c];
    pose_pub_.publish(pose);
    if (publish_tf_) {
      // map→odom = map→base (best particle) ⊕ (odom→base)⁻¹ at the same stamp.
      const Pose2D map_to_odom =
          rfid_trajectory_pf::compose(best, rfid_trajectory_pf::between(estimator_->lastOdometryPose(), Pose2D{}));
      geometry_msgs::TransformStamped t;
      t.header.stamp = stamp;
      t.header.frame_id = map_frame_;
      t.child_frame_id = odom_frame_;
      t.transform.translation.x = map_to_odom.x;
      t.transform.translation.y = map_to_odom.y;
      t.transform.rotation = yawQuaternion(map_to_odom.theta);
      tf_broadcaster_.sendTransform(t);
    }
  }

  void report() const {
    const auto c = estimator_->counters();
    const auto& o = estimator_->odometry().counters();
    ROS_INFO("rfid_trajectory_pf: %zu steps, %zu corrections, %zu resamplings; inventories %zu (invalid %zu, "
             "out of order %zu, empty %zu, before odometry %zu, stale odometry %zu), reads from unknown antennas "
             "%zu; odometry %zu (out of order %zu, jumps %zu, gaps %zu, non-finite %zu)",
             c.steps, c.corrections, c.resamplings, c.inventories + intake_.rejected, intake_.rejected,
             c.inventories_out_of_order, c.inventories_empty, c.inventories_no_odometry,
             c.inventories_stale_odometry, c.reads_unknown_antenna + intake_.dropped_reads, o.messages, o.out_of_order, o.jumps, o.gaps,
             o.non_finite);
  }

  std::unique_ptr<rfid_trajectory_pf::TrajectoryEstimator> estimator_;
  ros::Publisher path_pub_, particles_pub_, pose_pub_;
  ros::Subscriber odom_sub_, inventory_sub_;
  ros::WallTimer report_timer_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  std::string map_frame_, odom_frame_, base_frame_;
  bool publish_tf_ = false, publish_particles_ = true;
  int path_every_ = 1;
  std::size_t steps_ = 0, last_path_step_ = 0;
  rfid_trajectory_pf::InventoryIntakeCounters intake_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "rfid_trajectory_pf");
  ros::NodeHandle nh, pnh("~");
  try {
    TrajectoryPfNode node(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("rfid_trajectory_pf: %s", e.what());
    return 1;
  }
  return 0;
}
