#include "TrajectoryPfNode.h"

#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Path.h>

#include <cmath>
#include <utility>

#include "rfid_sensor_model/FingerprintModelFile.h"
#include "rfid_sensor_model/ros/InventoryConversion.h"
#include "rfid_core/ros/ParameterReading.h"
#include "rfid_trajectory_pf/TrajectoryConfigFile.h"
#include "rfid_core/ros/PoseConversion.h"

namespace rfid_trajectory_pf {
namespace {

using rfid_core::Pose2;
using rfid_core::wrapAngle;

using rfid_core::toPoseMsg;
using rfid_core::yawOf;
using rfid_core::yawQuaternion;

// Drop kinds on /diagnostics (dropped_<kind>); the README's diagnostics table explains each.
const char* const kDropKinds[] = {
    "inventory_invalid",      "unknown_antenna",        "inventory_empty",       "inventory_out_of_order",
    "inventory_before_odometry", "inventory_stale_odometry", "queue_overflow",    "discarded_at_restart",
    "odometry_out_of_order",  "odometry_non_finite",    "odometry_jump",         "odometry_gap",
    "stamp_not_set",          "stamp_future",           "stamp_too_old"};

}  // namespace

TrajectoryPfNode::TrajectoryPfNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
  rfid_trajectory_pf::TrajectoryConfig config;
  rfid_core::readConfig(pnh, config);
  const auto& p = config.estimator;
  const auto& f = p.filter;
  map_frame_ = config.node.map_frame;
  odom_frame_ = config.node.odom_frame;
  publish_tf_ = config.node.publish_tf;
  publish_particles_ = config.node.publish_particles;
  path_every_ = config.node.path_every;
  future_tolerance_ = config.node.future_tolerance;
  max_message_age_ = config.node.max_message_age;
  odom_time_ = rfid_core::TimeJumpDetector(config.node.time_jump_tolerance);
  clock_time_ = rfid_core::TimeJumpDetector(config.node.time_jump_tolerance);
  const std::string model_path = config.model;
  if (model_path.empty()) rfid_core::failParam(pnh, "model", "is required (a fingerprint model file)");
  std::shared_ptr<rfid_sensor_model::FingerprintModel> model;
  try {
    model = std::make_shared<rfid_sensor_model::FingerprintModel>(rfid_sensor_model::loadFingerprintModel(model_path));
  } catch (const std::exception& e) {
    rfid_core::failParam(pnh, "model", e.what());
  }
  try {
    estimator_ = std::make_unique<rfid_trajectory_pf::TrajectoryEstimator>(model, p);
  } catch (const std::invalid_argument& e) {  // names the parameter and its range
    ROS_FATAL_STREAM(e.what());
    throw;
  }
  if (f.heading_cue) {
    tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_);
  }
  diagnostics_ = std::make_unique<rfid_core::NodeDiagnostics>(
      nh, pnh, "rfid_trajectory_pf", "trajectory filter",
      [this](diagnostic_updater::DiagnosticStatusWrapper& stat) { fillStatus(stat); });
  for (const char* kind : kDropKinds) diagnostics_->declare(kind);
  path_pub_ = nh.advertise<nav_msgs::Path>("rfid/trajectory", 5, true);
  particles_pub_ = nh.advertise<geometry_msgs::PoseArray>("rfid/trajectory_particles", 1);
  pose_pub_ = nh.advertise<geometry_msgs::PoseWithCovarianceStamped>("rfid/trajectory_pose", 10);
  odom_sub_ = nh.subscribe("odom", 1000, &TrajectoryPfNode::onOdometry, this);
  inventory_sub_ = nh.subscribe("rfid/inventory", 1000, &TrajectoryPfNode::onInventory, this);
  // Wall timer: a clock that jumps back while no message arrives (paused bag) is noticed as well.
  clock_timer_ = nh.createWallTimer(ros::WallDuration(0.2), [this](const ros::WallTimerEvent&) { checkClock(); });
  ROS_INFO("rfid_trajectory_pf: %d particles, e_min %d, s_max %d, model %s", f.particles, f.e_min, f.s_max,
           model_path.c_str());
}

TrajectoryPfNode::~TrajectoryPfNode() {
  syncCounters();
  ROS_INFO("rfid_trajectory_pf: %zu steps, %zu corrections, %zu resamplings, %llu time jumps; dropped: %s",
           estimator_->counters().steps, estimator_->counters().corrections, estimator_->counters().resamplings,
           static_cast<unsigned long long>(time_jumps_), diagnostics_->summary().c_str());
}

bool TrajectoryPfNode::usableStamp(double t, const char* what) {
  if (!(t > 0.0)) {
    diagnostics_->drop("stamp_not_set", std::string(what) + " with stamp 0");
    return false;
  }
  const double now = ros::Time::now().toSec();
  if (now <= 0.0) return true;  // sim time before the first /clock: nothing to compare with
  if (future_tolerance_ > 0.0 && t > now + future_tolerance_) {
    diagnostics_->drop("stamp_future", std::string(what) + " stamped " + std::to_string(t - now) + " s after now");
    return false;
  }
  if (max_message_age_ > 0.0 && t < now - max_message_age_) {
    diagnostics_->drop("stamp_too_old", std::string(what) + " stamped " + std::to_string(now - t) + " s before now");
    return false;
  }
  return true;
}

void TrajectoryPfNode::checkClock() {
  const double now = ros::Time::now().toSec();
  if (clock_time_.observe(now) != rfid_core::TimeJumpDetector::Result::kJumpBack) return;
  const double newest = estimator_->started() ? estimator_->odometry().newestStamp() : 0.0;
  if (newest > now + clock_time_.tolerance()) {
    held_odometry_.clear();
    restart("ros::Time::now() went back to " + std::to_string(now) + " s, the filter's odometry reaches " +
            std::to_string(newest) + " s");
    odom_time_.reset();
  }
}

void TrajectoryPfNode::restart(const std::string& reason) {
  ++time_jumps_;
  last_jump_ = reason;
  last_jump_wall_ = ros::WallTime::now();
  ROS_WARN("rfid_trajectory_pf: time jump (%s): restarting the filter, a new trajectory begins", reason.c_str());
  estimator_->restart();
  steps_ = last_path_step_ = 0;
  syncCounters();
  nav_msgs::Path empty;  // tells viewers the old trajectory is gone
  empty.header.stamp = ros::Time::now();
  empty.header.frame_id = map_frame_;
  path_pub_.publish(empty);
}

void TrajectoryPfNode::onOdometry(const nav_msgs::Odometry::ConstPtr& msg) {
  checkClock();
  const double t = msg->header.stamp.toSec();
  if (!usableStamp(t, "odometry")) return;
  const auto& q = msg->pose.pose;
  const Pose2 pose = rfid_core::toPose2(q);
  if (base_frame_.empty() && !msg->child_frame_id.empty()) base_frame_ = msg->child_frame_id;
  const auto seen = odom_time_.observe(t);
  const bool behind = estimator_->started() && t < estimator_->odometry().newestStamp() - odom_time_.tolerance();
  if (behind && (seen == rfid_core::TimeJumpDetector::Result::kJumpBack || !held_odometry_.empty())) {
    // Odometry from well before the filter's: one stray message is refused as out of order, but
    // kJumpConfirm in a row are time having gone back (rosbag play --loop without --clock).
    held_odometry_.push_back({t, pose});
    if (held_odometry_.size() < kJumpConfirm) return;
    const auto held = std::move(held_odometry_);
    held_odometry_.clear();
    restart("odometry stamps went back to " + std::to_string(held.front().stamp) + " s from " +
            std::to_string(estimator_->odometry().newestStamp()) + " s");
    for (const auto& h : held) estimator_->addOdometry(h.stamp, h.pose);
    process();
    return;
  }
  for (const auto& h : held_odometry_) estimator_->addOdometry(h.stamp, h.pose);  // strays: out of order
  held_odometry_.clear();
  estimator_->addOdometry(t, pose);
  process();
}

void TrajectoryPfNode::onInventory(const rfid_msgs::Inventory::ConstPtr& msg) {
  checkClock();
  if (!usableStamp(msg->header.stamp.toSec(), "inventory")) return;
  rfid_sensor_model::InventoryRound round;
  std::string error;
  if (!rfid_sensor_model::toInventoryRound(*msg, round, &error)) {
    diagnostics_->drop("inventory_invalid", error);
    return;
  }
  if (tf_buffer_) lookUpAntennaMounts(round);
  estimator_->addInventory(round);
  process();
}

void TrajectoryPfNode::lookUpAntennaMounts(const rfid_sensor_model::InventoryRound& round) {
  if (base_frame_.empty()) return;  // the odometry's child frame, known with the first odometry message
  for (const auto& antenna : round.antennas) {
    if (estimator_->hasAntennaMount(antenna)) continue;
    try {
      const auto t = tf_buffer_->lookupTransform(base_frame_, antenna, ros::Time(0));
      const AntennaMount mount = AntennaMount::fromTransform(rfid_core::toIsometry(t.transform));
      estimator_->setAntennaMount(antenna, mount);
      ROS_INFO("rfid_trajectory_pf: heading cue: antenna %s looks %.1f deg from %s's x axis at z = %.2f m",
               antenna.c_str(), mount.yaw * 180.0 / M_PI, base_frame_.c_str(), mount.z);
    } catch (const tf2::TransformException& e) {
      // Tried again with the next round; said once a minute.
      auto& last = mount_warned_[antenna];
      if ((ros::WallTime::now() - last).toSec() > 60.0) {
        ROS_WARN("rfid_trajectory_pf: heading_cue: no tf %s -> %s yet (%s); its reads take no part in the cue",
                 base_frame_.c_str(), antenna.c_str(), e.what());
        last = ros::WallTime::now();
      }
    }
  }
}

void TrajectoryPfNode::syncCounters(const std::string& detail) {
  const auto c = estimator_->counters();
  const auto o = estimator_->odometryCounters();
  const std::pair<const char*, std::size_t> now[] = {
      {"unknown_antenna", c.reads_unknown_antenna},
      {"inventory_empty", c.inventories_empty},
      {"inventory_out_of_order", c.inventories_out_of_order},
      {"inventory_before_odometry", c.inventories_no_odometry},
      {"inventory_stale_odometry", c.inventories_stale_odometry},
      {"queue_overflow", c.inventories_queue_overflow},
      {"discarded_at_restart", c.inventories_discarded_at_restart},
      {"odometry_out_of_order", o.out_of_order},
      {"odometry_non_finite", o.non_finite},
      {"odometry_jump", o.jumps},
      {"odometry_gap", o.gaps}};
  for (const auto& [kind, count] : now) {
    std::size_t& seen = reported_[kind];
    if (count > seen) diagnostics_->drop(kind, detail, count - seen);
    seen = count;
  }
}

void TrajectoryPfNode::fillStatus(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  syncCounters();
  const auto c = estimator_->counters();
  const auto& filter = estimator_->filter();
  const bool recent_jump = time_jumps_ > 0 && (ros::WallTime::now() - last_jump_wall_).toSec() < 60.0;
  if (recent_jump) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "time jump, filter restarted: " + last_jump_);
  } else if (!estimator_->started()) {
    stat.mergeSummary(diagnostic_msgs::DiagnosticStatus::OK, "waiting for odometry");
  }
  const auto density = estimator_->fingerprintDensity();
  if (density.mismatch) {
    stat.mergeSummary(diagnostic_msgs::DiagnosticStatus::WARN,
                      "tag density unlike the model's training data: " + density.describe());
  }
  stat.add("keys_per_round", density.keys_per_round);
  stat.add("model_keys_per_round", density.model_keys_per_round);
  stat.add("time_jumps", time_jumps_);
  stat.add("last_time_jump", last_jump_.empty() ? "none" : last_jump_);
  stat.add("steps", c.steps);
  stat.add("steps_since_restart", steps_);
  stat.add("corrections", c.corrections);
  stat.add("resamplings", c.resamplings);
  stat.add("particles", filter.particleCount());
  stat.add("fingerprints", filter.index().size());
  stat.add("heading_cue_turns", filter.headingCueTurns().size());  // 0: off, or no antenna tf found yet
  stat.add("pending_rounds", estimator_->pendingRounds());
  stat.add("last_step_stamp", estimator_->started() ? filter.lastStamp() : 0.0);
  stat.add("clock", ros::Time::now().toSec());
}

void TrajectoryPfNode::process() {
  const auto reports = estimator_->process();
  syncCounters();
  if (reports.empty()) return;
  if (!density_warned_) {
    const auto density = estimator_->fingerprintDensity();
    if (density.mismatch) {
      density_warned_ = true;
      ROS_WARN("rfid_trajectory_pf: %s (factor %.2f > density_tolerance): the fingerprint model maps absolute "
               "tag counts to distances, so loop closures here will be biased; learn the model where tags "
               "are similar in density", density.describe().c_str(), density.factor);
    }
  }
  steps_ += reports.size();
  const auto& filter = estimator_->filter();
  const ros::Time stamp(filter.lastStamp());
  const Pose2 best = filter.particlePose(filter.bestParticle());

  if (steps_ - last_path_step_ >= static_cast<std::size_t>(path_every_) || last_path_step_ == 0) {
    nav_msgs::Path path;
    path.header.stamp = stamp;
    path.header.frame_id = map_frame_;
    for (const auto& s : estimator_->trajectory()) {
      geometry_msgs::PoseStamped ps;
      ps.header.stamp = ros::Time(s.stamp);
      ps.header.frame_id = map_frame_;
      ps.pose = toPoseMsg(s.pose);
      path.poses.push_back(ps);
    }
    path_pub_.publish(path);
    last_path_step_ = steps_;
  }
  if (publish_particles_ && particles_pub_.getNumSubscribers() > 0) {
    geometry_msgs::PoseArray array;
    array.header.stamp = stamp;
    array.header.frame_id = map_frame_;
    for (int i = 0; i < filter.particleCount(); ++i) array.poses.push_back(toPoseMsg(filter.particlePose(i)));
    particles_pub_.publish(array);
  }
  geometry_msgs::PoseWithCovarianceStamped pose;
  pose.header.stamp = stamp;
  pose.header.frame_id = map_frame_;
  Pose2 mean;
  double cov[9];
  filter.meanAndCovariance(mean, cov);
  pose.pose.pose = toPoseMsg(best);
  // (x, y, θ) covariance into the 6×6 (x, y, z, roll, pitch, yaw) layout.
  const int idx[3] = {0, 1, 5};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) pose.pose.covariance[6 * idx[r] + idx[c]] = cov[3 * r + c];
  pose_pub_.publish(pose);
  if (publish_tf_) {
    // map→odom = map→base (best particle) ⊕ (odom→base)⁻¹ at the same stamp.
    const Pose2 map_to_odom =
        rfid_core::compose(best, rfid_core::between(estimator_->lastOdometryPose(), Pose2{}));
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

}  // namespace rfid_trajectory_pf
