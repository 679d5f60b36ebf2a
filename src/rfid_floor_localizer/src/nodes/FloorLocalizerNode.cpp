#include "FloorLocalizerNode.h"

#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <tf2/utils.h>
#include <visualization_msgs/MarkerArray.h>

#include <sstream>

#include "rfid_sensor_model/ros/InventoryConversion.h"
#include "rfid_core/ros/ParameterReading.h"
#include "rfid_core/ros/PoseConversion.h"

namespace rfid_floor_localizer {
namespace {

using rfid_core::yawQuaternion;

// Reads every parameter of the table (config/floor_localizer.yaml documents each) from the private namespace.
FloorLocalizerConfig readConfig(const ros::NodeHandle& pnh) {
  FloorLocalizerConfig c;
  rfid_core::readConfig(pnh, c);
  if (c.floor_map.empty()) rfid_core::failParam(pnh, "floor_map", "is required (path of the floor map YAML)");
  return c;
}

std::string list(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ",") + x;
  return s;
}

}  // namespace

FloorLocalizerNode::FloorLocalizerNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
    : config_(readConfig(pnh)),
      tf_listener_(tf_buffer_),
      diagnostics_(nh, pnh, "rfid_floor_localizer", "floor localizer",
                   [this](diagnostic_updater::DiagnosticStatusWrapper& stat) { fillStatus(stat); }) {
  for (const std::string& kind : FloorPipeline::dropKinds()) diagnostics_.declare(kind);
  try {
    map_ = std::make_unique<FloorMap>(FloorMap::loadYaml(config_.floor_map));
  } catch (const std::exception& e) {
    rfid_core::failParam(pnh, "floor_map", e.what());
  }
  for (const std::string& e : config_.localizer.estimators) {
    // 1 s of poses at 100 Hz odometry: a slow subscriber (rospy) loses none while it catches up.
    pose_pubs_[e] = nh.advertise<geometry_msgs::PoseWithCovarianceStamped>("rfid_floor/" + e + "/pose", 100);
  }
  if (config_.publish_particles) particles_pub_ = nh.advertise<geometry_msgs::PoseArray>("rfid_floor/mcpf/particles", 1);
  markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>("rfid_floor/floor_tags", 1, true);
  odom_sub_ = nh.subscribe("odom", 200, &FloorLocalizerNode::onOdometry, this);
  reads_sub_ = nh.subscribe("rfid/floor_reads", 200, &FloorLocalizerNode::onFloorReads, this);
  if (config_.use_coupling_error) coupling_sub_ = nh.subscribe("odom_coupling_error", 200, &FloorLocalizerNode::onCouplingError, this);

  publishMarkers();
  if (config_.marker_period > 0.0) {
    marker_timer_ = nh.createWallTimer(ros::WallDuration(config_.marker_period), [this](const ros::WallTimerEvent&) { publishMarkers(); });
  }
  start_ = std::chrono::steady_clock::now();
  ROS_INFO_STREAM("rfid_floor_localizer: " << map_->size() << " floor tags from " << config_.floor_map
                  << ", estimators " << list(config_.localizer.estimators) << ", primary " << config_.primary
                  << ", reorder delay " << config_.pipeline.reorder_delay << " s");
}

FloorLocalizerNode::~FloorLocalizerNode() {
  if (pipeline_) ROS_INFO_STREAM("rfid_floor_localizer: " << countersText() << "; dropped: " << diagnostics_.summary());
}

bool FloorLocalizerNode::ready() {
  if (pipeline_) return true;
  FloorLocalizerParams params = config_.localizer;
  try {
    const auto t = tf_buffer_.lookupTransform(config_.base_frame, config_.antenna_frame, ros::Time(0));
    params.measurement.antenna_offset = FloorMeasurementModel::antennaOffsetOnFloor(rfid_core::toIsometry(t.transform));
  } catch (const tf2::TransformException& e) {
    const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (waited < config_.antenna_tf_timeout) {
      diagnostics_.drop("before_localization", "no tf " + config_.base_frame + " -> " + config_.antenna_frame + " yet");
      return false;
    }
    ROS_WARN_STREAM("rfid_floor_localizer: no tf " << config_.base_frame << " -> " << config_.antenna_frame
                    << " after " << config_.antenna_tf_timeout << " s (" << e.what() << "): antenna at the robot centre");
  }
  // The antenna pose is kept across resets (a static transform: tf may forget it on a jump back in time).
  pipeline_ = std::make_unique<FloorPipeline>(*map_, config_.detectionArea(), params, config_.pipeline);
  pipeline_->onDrop([this](const std::string& kind, const std::string& detail) { diagnostics_.drop(kind, detail); });
  pipeline_->onStep([this](double stamp, bool first) { onStep(stamp, first); });
  pipeline_->onReset([this](double from, double to) { onReset(from, to); });
  const PoseVector& o = params.measurement.antenna_offset;
  ROS_INFO("rfid_floor_localizer: antenna at (%.3f, %.3f, %.1f deg) in %s", o.x(), o.y(), o.z() * 180 / M_PI,
           config_.base_frame.c_str());
  return true;
}

bool FloorLocalizerNode::fromFuture(const ros::Time& stamp, const char* what) {
  const double now = ros::Time::now().toSec();
  if (now <= 0.0 || stamp.toSec() <= now + config_.future_tolerance) return false;
  std::ostringstream s;
  s.precision(12);
  s << what << " stamped " << stamp.toSec() << ", clock at " << now;
  diagnostics_.drop("from_future", s.str());
  return true;
}

void FloorLocalizerNode::onCouplingError(const geometry_msgs::Vector3StampedConstPtr& msg) {
  if (!ready() || fromFuture(msg->header.stamp, "coupling error")) return;
  pipeline_->addCouplingError(msg->header.stamp.toSec(), msg->vector.x);
}

void FloorLocalizerNode::onFloorReads(const rfid_msgs::InventoryConstPtr& msg) {
  if (!ready()) return;
  rfid_sensor_model::InventoryRound round;
  std::string error;
  if (!rfid_sensor_model::toInventoryRound(*msg, round, &error)) {
    diagnostics_.drop("malformed", "floor read: " + error);
    return;
  }
  if (fromFuture(msg->header.stamp, "floor read")) return;
  std::vector<std::string> uids;
  for (const auto& r : round.reads) uids.push_back(r.epc);
  pipeline_->addRead(round.stamp, uids);
}

void FloorLocalizerNode::onOdometry(const nav_msgs::OdometryConstPtr& msg) {
  if (!ready() || fromFuture(msg->header.stamp, "odometry")) return;
  const auto& p = msg->pose.pose;
  // The exact stamp to publish the poses of this step with (the pipeline works in seconds).
  stamps_.emplace_back(msg->header.stamp.toSec(), msg->header.stamp);
  while (stamps_.size() > 10000) stamps_.pop_front();
  pipeline_->addOdometry(msg->header.stamp.toSec(), PoseVector(p.position.x, p.position.y, rfid_core::yawOf(p.orientation)));
}

ros::Time FloorLocalizerNode::stampOf(double seconds) {
  while (!stamps_.empty() && stamps_.front().first < seconds) stamps_.pop_front();
  if (!stamps_.empty() && stamps_.front().first == seconds) return stamps_.front().second;
  ros::Time t;
  t.fromSec(seconds);
  return t;
}

void FloorLocalizerNode::onStep(double seconds, bool first) {
  const FloorLocalizer& loc = pipeline_->localizer();
  if (first) {
    const PoseVector g = loc.globalLocalization().pose();
    ROS_INFO("rfid_floor_localizer: global localization at (%.3f, %.3f, %.1f deg)", g.x(), g.y(), g.z() * 180 / M_PI);
  }
  const ros::Time stamp = stampOf(seconds);
  for (const auto& e : loc.estimators()) publishPose(*e, stamp);
  if (config_.publish_tf) publishTf(stamp);
  if (config_.publish_particles) publishParticles(stamp);
}

void FloorLocalizerNode::onReset(double from, double to) {
  ROS_WARN("rfid_floor_localizer: time jumped back from %.3f to %.3f s (bag looped or restarted?): all "
           "estimators reset, waiting for a new global localization", from, to);
  std::ostringstream s;
  s.precision(12);
  s << from << " -> " << to;
  last_jump_ = s.str();
  last_particles_ = ros::Time();
  stamps_.clear();
}

void FloorLocalizerNode::publishPose(const FloorEstimator& e, const ros::Time& stamp) {
  geometry_msgs::PoseWithCovarianceStamped m;
  m.header.stamp = stamp;
  m.header.frame_id = config_.map_frame;
  const PoseVector x = e.pose();
  m.pose.pose.position.x = x.x();
  m.pose.pose.position.y = x.y();
  m.pose.pose.orientation = yawQuaternion(x.z());
  const Eigen::Matrix3d c = e.covariance();
  const int idx[3] = {0, 1, 5};  // x, y, yaw in the 6 x 6 (x, y, z, roll, pitch, yaw)
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) m.pose.covariance[static_cast<std::size_t>(idx[r] * 6 + idx[k])] = c(r, k);
  }
  pose_pubs_[e.name()].publish(m);
}

void FloorLocalizerNode::publishTf(const ros::Time& stamp) {
  const FloorLocalizer& loc = pipeline_->localizer();
  const FloorEstimator* primary = loc.estimator(config_.primary);
  if (primary == nullptr) return;
  const PoseVector t = loc.mapFromOdom(*primary);
  geometry_msgs::TransformStamped m;
  // Valid a little beyond the newest odometry, as amcl does, so that map -> base_link resolves there: the
  // step is reorder_delay behind the newest odometry.
  m.header.stamp = stamp + ros::Duration(config_.pipeline.reorder_delay + config_.transform_tolerance);
  m.header.frame_id = config_.map_frame;
  m.child_frame_id = config_.odom_frame;
  m.transform.translation.x = t.x();
  m.transform.translation.y = t.y();
  m.transform.rotation = yawQuaternion(t.z());
  tf_broadcaster_.sendTransform(m);
}

void FloorLocalizerNode::publishParticles(const ros::Time& stamp) {
  const auto* mcpf = dynamic_cast<const Mcpf*>(pipeline_->localizer().estimator("mcpf"));
  if (mcpf == nullptr || particles_pub_.getNumSubscribers() == 0) return;
  if (!last_particles_.isZero() && stamp >= last_particles_ && (stamp - last_particles_).toSec() < config_.particles_period) {
    return;
  }
  last_particles_ = stamp;
  geometry_msgs::PoseArray a;
  a.header.stamp = stamp;
  a.header.frame_id = config_.map_frame;
  a.poses.resize(mcpf->particles().size());
  for (std::size_t i = 0; i < a.poses.size(); ++i) {
    const PoseVector& x = mcpf->particles()[i];
    a.poses[i].position.x = x.x();
    a.poses[i].position.y = x.y();
    a.poses[i].orientation = yawQuaternion(x.z());
  }
  particles_pub_.publish(a);
}

void FloorLocalizerNode::publishMarkers() {
  visualization_msgs::MarkerArray array;
  visualization_msgs::Marker tags;
  tags.header.frame_id = config_.map_frame;
  tags.header.stamp = ros::Time(0);
  tags.ns = "floor_tags";
  tags.id = 0;
  tags.type = visualization_msgs::Marker::CUBE_LIST;
  tags.action = visualization_msgs::Marker::ADD;
  tags.pose.orientation.w = 1.0;
  tags.scale.x = tags.scale.y = 0.045;  // NaviFloor tags are 45 mm squares
  tags.scale.z = 0.002;
  tags.color.r = 0.9f;
  tags.color.g = 0.6f;
  tags.color.b = 0.1f;
  tags.color.a = 1.0f;
  tags.points.reserve(map_->size());
  for (const FloorTag& t : map_->tags()) {
    geometry_msgs::Point p;
    p.x = t.position.x();
    p.y = t.position.y();
    tags.points.push_back(p);
  }
  array.markers.push_back(tags);
  markers_pub_.publish(array);
}

std::string FloorLocalizerNode::countersText() const {
  const FloorLocalizerCounters& c = pipeline_->localizer().counters();
  std::ostringstream s;
  s << "odometry " << c.odometry_messages << ", steps " << c.steps << ", polls " << c.reads << " (" << c.tag_reads
    << " with a tag) since the last reset, time jumps " << pipeline_->timeJumps();
  return s.str();
}

void FloorLocalizerNode::fillStatus(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  if (!pipeline_) {
    stat.mergeSummary(diagnostic_msgs::DiagnosticStatus::WARN,
                      "waiting for tf " + config_.base_frame + " -> " + config_.antenna_frame);
    stat.add("localized", false);
    return;
  }
  const FloorLocalizer& loc = pipeline_->localizer();
  const FloorLocalizerCounters& c = loc.counters();
  if (!loc.localized()) stat.mergeSummary(diagnostic_msgs::DiagnosticStatus::WARN, "not localized yet (needs two distinct tags)");
  stat.add("localized", loc.localized());
  stat.add("time_jumps", pipeline_->timeJumps());
  stat.add("last_time_jump", last_jump_.empty() ? std::string("none") : last_jump_);
  stat.add("odometry_messages", c.odometry_messages);
  stat.add("steps", c.steps);
  stat.add("reads", c.reads);
  stat.add("tag_reads", c.tag_reads);
  stat.add("reads_for_global_localization", c.reads_before_localization);
  stat.add("queued", pipeline_->queued());
}

}  // namespace rfid_floor_localizer
