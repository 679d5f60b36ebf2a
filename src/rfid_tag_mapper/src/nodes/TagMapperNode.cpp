#include "TagMapperNode.h"

#include <geometry_msgs/TransformStamped.h>
#include <rfid_msgs/TagMap.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <visualization_msgs/MarkerArray.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fstream>

#include <rfid_sensor_model/AntennaModelFile.h>
#include <rfid_sensor_model/ros/InventoryConversion.h>
#include <rfid_sensor_model/ros/ParamCheck.h>

#include "rfid_tag_mapper/TagMapFile.h"

namespace rfid_tag_mapper {

namespace {

Eigen::Isometry3d toIso(const geometry_msgs::Transform& t) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z);
  out.linear() = Eigen::Quaterniond(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z).normalized().toRotationMatrix();
  return out;
}

Eigen::Isometry3d toIso(const geometry_msgs::Pose& p) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  out.linear() = Eigen::Quaterniond(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z).normalized().toRotationMatrix();
  return out;
}

// Interpolated pose of a time-ordered buffer at t (nothing outside its span).
std::optional<Eigen::Isometry3d> interpolate(const std::deque<std::pair<double, Eigen::Isometry3d>>& buf, double t) {
  if (buf.empty() || t < buf.front().first || t > buf.back().first) return std::nullopt;
  auto hi = std::lower_bound(buf.begin(), buf.end(), t, [](const auto& e, double v) { return e.first < v; });
  if (hi == buf.begin()) return hi->second;
  auto lo = hi - 1;
  const double span = hi->first - lo->first;
  const double a = span > 0.0 ? (t - lo->first) / span : 0.0;
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = (1.0 - a) * lo->second.translation() + a * hi->second.translation();
  out.linear() = Eigen::Quaterniond(lo->second.linear()).slerp(a, Eigen::Quaterniond(hi->second.linear())).toRotationMatrix();
  return out;
}


}  // namespace

TagMapperNode::TagMapperNode(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), tf_buffer_(ros::Duration(120.0)), tf_listener_(tf_buffer_) {
  using rfid_sensor_model::readParam;
  using rfid_sensor_model::readParamChoice;
  TagMapperParams p;
  const std::string dims = readParamChoice(pnh_, "dims", "3", {"2", "3"});
  p.filter.dims = dims == "2" ? FilterDims::k2D : FilterDims::k3D;
  p.filter.particles = readParam(pnh_, "particles", dims == "2" ? 1000 : 13000, 1, 10000000);
  p.filter.z_min = readParam(pnh_, "z_min", 0.0, -100.0, 100.0);
  p.filter.z_max = readParam(pnh_, "z_max", 3.0, p.filter.z_min, 100.0);
  p.filter.z_levels = readParam(pnh_, "z_levels", 0, 0, 1000);
  p.filter.fixed_height = readParam(pnh_, "fixed_height", 1.0, -100.0, 100.0);
  p.filter.init_range = readParam(pnh_, "init_range", 0.0, 0.0, 1000.0);
  p.filter.collapse_detections = readParam(pnh_, "collapse_detections", 3, 1, 1000);
  p.filter.compact_enabled = readParam(pnh_, "compact/enabled", true);
  p.filter.converge_std = readParam(pnh_, "compact/converge_std", 0.15, 1e-3, 10.0);
  p.filter.converge_min_detections = readParam(pnh_, "compact/min_detections", 30, 1, 1000000);
  p.filter.disagree_p_detect = readParam(pnh_, "compact/disagree_p_detect", 0.05, 0.0, 0.99);
  p.filter.expand_after = readParam(pnh_, "compact/expand_after", 2, 1, 1000);
  p.filter.expand_particles = readParam(pnh_, "compact/expand_particles", 3000, 1, 10000000);
  p.filter.expand_inflation = readParam(pnh_, "compact/expand_inflation", 3.0, 1.0, 100.0);
  p.kld.enabled = readParam(pnh_, "kld/enabled", true);
  p.kld.delta = readParam(pnh_, "kld/delta", 0.01, 1e-9, 0.5);
  p.kld.epsilon = readParam(pnh_, "kld/epsilon", 0.01, 1e-6, 1.0);
  p.kld.bin_size = readParam(pnh_, "kld/bin_size", 0.5, 0.01, 100.0);
  p.kld.k_min = readParam(pnh_, "kld/k_min", 1000, 1, 10000000);
  p.kld.n_max = readParam(pnh_, "kld/n_max", 300000, 1, 100000000);
  p.negative_information = readParam(pnh_, "negative_information", true);
  p.likelihood_exponent = readParam(pnh_, "likelihood_exponent", 1.0, 1e-3, 1.0);
  p.shard_count = readParam(pnh_, "shard_count", 1, 1, 100000);
  p.shard_index = readParam(pnh_, "shard_index", 0, 0, p.shard_count - 1);
  p.threads = readParam(pnh_, "threads", 1, 1, 64);
  p.batch_rounds = 1;
  p.seed = static_cast<std::uint64_t>(readParam(pnh_, "seed", 0, 0, 2147483647));
  p.rss_min = readParam(pnh_, "rss_min", -100.0, -200.0, 50.0);
  p.rss_max = readParam(pnh_, "rss_max", 0.0, p.rss_min, 50.0);
  p.antennas = readParam(pnh_, "antennas", std::vector<std::string>{});
  map_frame_ = readParam<std::string>(pnh_, "map_frame", "map");
  base_frame_ = readParam<std::string>(pnh_, "base_frame", "base_link");
  pose_source_ = readParamChoice(pnh_, "pose_source", "tf", {"tf", "amcl"});
  tf_wait_ = readParam(pnh_, "tf_wait", 0.5, 0.0, 10.0);
  map_file_ = readParam<std::string>(pnh_, "map_file", "");
  particle_tags_ = readParam(pnh_, "particle_tags", std::vector<std::string>{"*"});
  particles_max_points_ = readParam(pnh_, "particles_max_points", 50000, 0, 10000000);
  marker_scale_sigma_ = readParam(pnh_, "marker_sigma", 2.0, 0.1, 10.0);
  const double publish_rate = readParam(pnh_, "publish_rate", 1.0, 0.01, 100.0);
  const double autosave_period = readParam(pnh_, "autosave_period", 30.0, 0.0, 86400.0);
  const bool resume = readParam(pnh_, "resume", true);
  const std::string model_file = readParam<std::string>(pnh_, "model_file", "");
  if (model_file.empty()) rfid_sensor_model::failParam(pnh_, "model_file", "is required (an antenna model YAML)");

  try {
    mapper_ = std::make_unique<TagMapper>(p);
    mapper_->setModel(std::make_shared<rfid_sensor_model::AntennaModel>(rfid_sensor_model::loadAntennaModel(model_file)));
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("rfid_tag_mapper: " << e.what());
    throw;
  }
  ROS_INFO_STREAM("rfid_tag_mapper: " << dims << "D, " << p.filter.particles << " particles, KLD "
                                      << (p.kld.enabled ? "on" : "off") << ", negative information "
                                      << (p.negative_information ? "on" : "off") << ", shard " << p.shard_index
                                      << "/" << p.shard_count << ", poses from " << pose_source_);
  if (resume && !map_file_.empty() && std::ifstream(map_file_).good()) {
    try {
      const int n = mapper_->load(loadTagMap(map_file_));
      ROS_INFO_STREAM("rfid_tag_mapper: resumed " << n << " tags from " << map_file_);
    } catch (const std::exception& e) {
      ROS_ERROR_STREAM("rfid_tag_mapper: cannot resume from " << map_file_ << ": " << e.what() << " (starting empty)");
    }
  }

  map_pub_ = nh_.advertise<rfid_msgs::TagMap>("rfid/tag_map", 1, true);
  marker_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("rfid/tag_markers", 1, true);
  particle_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("rfid/tag_particles", 1, true);
  inventory_sub_ = nh_.subscribe("rfid/inventory", 100, &TagMapperNode::inventoryCallback, this);
  if (pose_source_ == "amcl") {
    amcl_sub_ = nh_.subscribe("amcl_pose", 10, &TagMapperNode::amclCallback, this);
    odom_sub_ = nh_.subscribe("odom", 200, &TagMapperNode::odomCallback, this);
  }
  save_srv_ = pnh_.advertiseService("save_map", &TagMapperNode::saveMapService, this);
  load_srv_ = pnh_.advertiseService("load_map", &TagMapperNode::loadMapService, this);
  reset_srv_ = pnh_.advertiseService("reset_tag", &TagMapperNode::resetTagService, this);
  publish_timer_ = nh_.createTimer(ros::Duration(1.0 / publish_rate), [this](const ros::TimerEvent&) { publish(); });
  pending_timer_ = nh_.createTimer(ros::Duration(0.05), [this](const ros::TimerEvent&) { processPending(false); });
  if (autosave_period > 0.0 && !map_file_.empty()) {
    autosave_timer_ = nh_.createTimer(ros::Duration(autosave_period), [this](const ros::TimerEvent&) {
      std::string message;
      if (!saveMap(map_file_, message)) ROS_ERROR_STREAM_THROTTLE(60.0, "rfid_tag_mapper: autosave: " << message);
    });
  }
}

void TagMapperNode::inventoryCallback(const rfid_msgs::Inventory::ConstPtr& msg) {
  pending_.push_back(msg);
  if (pending_.size() > 10000) {
    ROS_WARN_THROTTLE(5.0, "rfid_tag_mapper: more than 10000 inventories wait for poses; dropping the oldest");
    pending_.pop_front();
  }
  processPending(false);
}

void TagMapperNode::processPending(bool force) {
  const double now = ros::Time::now().toSec();
  while (!pending_.empty()) {
    const auto& msg = *pending_.front();
    const double stamp = msg.header.stamp.toSec();
    bool ready = force || now - stamp > tf_wait_ || now < stamp - 1.0;  // waited long enough, or clock jumped
    if (!ready) {
      if (pose_source_ == "amcl") {
        ready = !odom_.empty() && odom_.back().stamp >= stamp;
      } else {
        ready = !msg.antennas.empty() && tf_buffer_.canTransform(map_frame_, msg.antennas.front(), msg.header.stamp);
      }
    }
    if (!ready) break;
    const auto front = pending_.front();
    pending_.pop_front();
    processOne(*front);
  }
}

void TagMapperNode::resetPoseBuffers(const std::string& why) {
  ++pose_resets_;
  ROS_WARN_STREAM_THROTTLE(10.0, "rfid_tag_mapper: " << why << ": clearing the pose buffers (" << pose_resets_ << " so far)");
  tf_buffer_.clear();
  odom_.clear();
  amcl_.clear();
}

void TagMapperNode::processOne(const rfid_msgs::Inventory& msg) {
  rfid_sensor_model::InventoryRound round;
  std::string error;
  if (!rfid_sensor_model::toInventoryRound(msg, round, &error)) {
    ++malformed_;
    ROS_WARN_STREAM_THROTTLE(10.0, "rfid_tag_mapper: skipping malformed inventory (" << malformed_ << " so far): " << error);
    return;
  }
  if (last_inventory_stamp_ >= 0.0 && round.stamp < last_inventory_stamp_) {
    resetPoseBuffers("inventory time jumped back by " + std::to_string(last_inventory_stamp_ - round.stamp) + " s");
  }
  last_inventory_stamp_ = round.stamp;
  newest_stamp_ = std::max(newest_stamp_, round.stamp);
  const RoundStatus s = mapper_->processRound(
      round, [this](const std::string& frame, double stamp) { return antennaPose(frame, stamp); });
  const auto& st = mapper_->stats();
  if (s.unknown_antenna) ROS_WARN_STREAM_THROTTLE(10.0, "rfid_tag_mapper: reads from antennas without a model: " << st.reads_unknown_antenna << " so far");
  if (s.no_pose) ROS_WARN_STREAM_THROTTLE(10.0, "rfid_tag_mapper: reads without an antenna pose near their stamp: " << st.reads_no_pose << " so far");
  if (s.bad_rss) ROS_WARN_STREAM_THROTTLE(10.0, "rfid_tag_mapper: reads with RSS outside [rss_min, rss_max]: " << st.reads_bad_rss << " so far");
  if (s.nan_rss) ROS_WARN_STREAM_THROTTLE(10.0, "rfid_tag_mapper: reads without RSS (used as detections only): " << st.reads_nan_rss << " so far");
  for (const auto& event : mapper_->takeEvents()) ROS_WARN_STREAM_THROTTLE(1.0, "rfid_tag_mapper: " << event);
}

std::optional<Eigen::Isometry3d> TagMapperNode::antennaPose(const std::string& frame, double stamp) {
  try {
    if (pose_source_ == "tf") {
      return toIso(tf_buffer_.lookupTransform(map_frame_, frame, ros::Time(stamp)).transform);
    }
    const auto base = basePoseFromAmcl(stamp);
    if (!base) return std::nullopt;
    return *base * toIso(tf_buffer_.lookupTransform(base_frame_, frame, ros::Time(0)).transform);
  } catch (const tf2::TransformException&) {
    return std::nullopt;
  }
}

std::optional<Eigen::Isometry3d> TagMapperNode::basePoseFromAmcl(double stamp) const {
  // map->base(t) = amcl(t_a) * odom(t_a)^-1 * odom(t), t_a the newest AMCL update not after t.
  const StampedIso* a = nullptr;
  for (auto it = amcl_.rbegin(); it != amcl_.rend(); ++it) {
    if (it->stamp <= stamp) {
      a = &*it;
      break;
    }
  }
  if (a == nullptr) return std::nullopt;
  std::deque<std::pair<double, Eigen::Isometry3d>> buf;
  for (const auto& o : odom_) buf.emplace_back(o.stamp, o.pose);
  const auto oa = interpolate(buf, a->stamp);
  const auto ot = interpolate(buf, stamp);
  if (!oa || !ot) return std::nullopt;
  return a->pose * oa->inverse() * *ot;
}

void TagMapperNode::amclCallback(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg) {
  const double t = msg->header.stamp.toSec();
  if (!amcl_.empty() && t < amcl_.back().stamp) resetPoseBuffers("/amcl_pose time jumped back");
  amcl_.push_back({t, toIso(msg->pose.pose)});
  while (amcl_.size() > 50) amcl_.pop_front();
}

void TagMapperNode::odomCallback(const nav_msgs::Odometry::ConstPtr& msg) {
  const double t = msg->header.stamp.toSec();
  if (!odom_.empty() && t < odom_.back().stamp) resetPoseBuffers("/odom time jumped back");
  odom_.push_back({t, toIso(msg->pose.pose)});
  while (!odom_.empty() && odom_.front().stamp < t - 60.0) odom_.pop_front();
}

void TagMapperNode::publish() {
  const auto tags = mapper_->estimates();
  rfid_msgs::TagMap map;
  map.header.frame_id = map_frame_;
  map.header.stamp = ros::Time(newest_stamp_);
  for (const auto& t : tags) {
    rfid_msgs::TagEstimate e;
    e.epc = t.epc;
    e.position.x = t.position.x();
    e.position.y = t.position.y();
    e.position.z = t.position.z();
    for (int k = 0; k < 9; ++k) e.covariance[k] = t.covariance(k / 3, k % 3);
    e.detections = static_cast<std::uint32_t>(t.detections);
    e.particles = static_cast<std::uint32_t>(t.particles);
    e.converged = t.converged;
    map.tags.push_back(std::move(e));
  }
  map_pub_.publish(map);
  if (marker_pub_.getNumSubscribers() > 0) publishMarkers(tags, map.header.stamp);
  if (particle_pub_.getNumSubscribers() > 0 && !particle_tags_.empty()) publishParticles(map.header.stamp);
}

void TagMapperNode::publishMarkers(const std::vector<TagEstimate>& tags, const ros::Time& stamp) {
  visualization_msgs::MarkerArray array;
  visualization_msgs::Marker clear;
  clear.action = visualization_msgs::Marker::DELETEALL;
  array.markers.push_back(clear);
  int id = 0;
  for (const auto& t : tags) {
    visualization_msgs::Marker m;
    m.header.frame_id = map_frame_;
    m.header.stamp = stamp;
    m.pose.position.x = t.position.x();
    m.pose.position.y = t.position.y();
    m.pose.position.z = t.position.z();
    m.pose.orientation.w = 1.0;
    m.ns = "tags";
    m.id = id++;
    m.type = visualization_msgs::Marker::SPHERE;
    m.scale.x = m.scale.y = m.scale.z = 0.08;
    m.color.r = t.converged ? 0.1f : 1.0f;
    m.color.g = t.converged ? 0.8f : 0.5f;
    m.color.b = 0.1f;
    m.color.a = 1.0f;
    array.markers.push_back(m);
    // Ellipsoid: axes along the covariance's eigenvectors, marker_sigma standard deviations.
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(t.covariance);
    Eigen::Matrix3d axes = eig.eigenvectors();
    if (axes.determinant() < 0) axes.col(0) *= -1.0;
    const Eigen::Quaterniond q(axes);
    const Eigen::Vector3d sd = eig.eigenvalues().cwiseMax(1e-6).cwiseSqrt();
    m.ns = "covariance";
    m.pose.orientation.x = q.x();
    m.pose.orientation.y = q.y();
    m.pose.orientation.z = q.z();
    m.pose.orientation.w = q.w();
    m.scale.x = std::max(0.01, 2.0 * marker_scale_sigma_ * sd.x());
    m.scale.y = std::max(0.01, 2.0 * marker_scale_sigma_ * sd.y());
    m.scale.z = std::max(0.01, 2.0 * marker_scale_sigma_ * sd.z());
    m.color.a = 0.3f;
    array.markers.push_back(m);
    m.ns = "labels";
    m.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    m.pose.orientation = geometry_msgs::Quaternion();
    m.pose.orientation.w = 1.0;
    m.pose.position.z += 0.12;
    m.scale.x = m.scale.y = m.scale.z = 0.08;
    m.color.r = m.color.g = m.color.b = 1.0f;
    m.color.a = 1.0f;
    m.text = t.epc.size() > 8 ? t.epc.substr(t.epc.size() - 8) : t.epc;
    array.markers.push_back(m);
  }
  marker_pub_.publish(array);
}

void TagMapperNode::publishParticles(const ros::Time& stamp) {
  std::vector<std::string> epcs = particle_tags_;
  if (std::find(epcs.begin(), epcs.end(), "*") != epcs.end()) epcs = mapper_->epcs();
  std::vector<std::array<float, 4>> points;  // x, y, z, weight relative to the tag's largest
  for (const auto& epc : epcs) {
    const TagFilter* f = mapper_->filter(epc);
    if (f == nullptr || f->size() == 0) continue;
    const auto w = f->weights();
    const double w_max = *std::max_element(w.begin(), w.end());
    for (int i = 0; i < f->size(); ++i) {
      if (static_cast<int>(points.size()) >= particles_max_points_) break;
      if (w[i] < 1e-4 * w_max) continue;
      const Eigen::Vector3d p = f->position(i);
      points.push_back({static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()),
                        static_cast<float>(w[i] / w_max)});
    }
  }
  sensor_msgs::PointCloud2 cloud;
  cloud.header.frame_id = map_frame_;
  cloud.header.stamp = stamp;
  sensor_msgs::PointCloud2Modifier mod(cloud);
  mod.setPointCloud2FieldsByString(2, "xyz", "rgb");
  mod.resize(points.size());
  sensor_msgs::PointCloud2Iterator<float> x(cloud, "x"), y(cloud, "y"), z(cloud, "z");
  sensor_msgs::PointCloud2Iterator<std::uint8_t> r(cloud, "r"), g(cloud, "g"), b(cloud, "b");
  for (const auto& pt : points) {
    *x = pt[0];
    *y = pt[1];
    *z = pt[2];
    // Blue (low weight) to red (the tag's heaviest particle).
    *r = static_cast<std::uint8_t>(255.0f * pt[3]);
    *g = static_cast<std::uint8_t>(60.0f);
    *b = static_cast<std::uint8_t>(255.0f * (1.0f - pt[3]));
    ++x, ++y, ++z, ++r, ++g, ++b;
  }
  particle_pub_.publish(cloud);
}

bool TagMapperNode::saveMap(const std::string& path, std::string& message) {
  if (path.empty()) {
    message = "no path given and no map_file configured";
    return false;
  }
  try {
    const auto tags = mapper_->estimates();
    saveTagMap(path, tags, map_frame_);
    message = "wrote " + std::to_string(tags.size()) + " tags to " + path;
    return true;
  } catch (const std::exception& e) {
    message = e.what();
    return false;
  }
}

bool TagMapperNode::saveMapService(rfid_msgs::SaveMap::Request& req, rfid_msgs::SaveMap::Response& res) {
  res.success = saveMap(req.path.empty() ? map_file_ : req.path, res.message);
  return true;
}

bool TagMapperNode::loadMapService(rfid_msgs::LoadMap::Request& req, rfid_msgs::LoadMap::Response& res) {
  const std::string path = req.path.empty() ? map_file_ : req.path;
  try {
    if (path.empty()) throw std::runtime_error("no path given and no map_file configured");
    const int n = mapper_->load(loadTagMap(path));
    res.success = true;
    res.message = "loaded " + std::to_string(n) + " tags from " + path;
    publish();
  } catch (const std::exception& e) {
    res.success = false;
    res.message = e.what();
  }
  return true;
}

bool TagMapperNode::resetTagService(rfid_msgs::ResetTag::Request& req, rfid_msgs::ResetTag::Response& res) {
  if (req.epc == "*") {
    const std::size_t n = mapper_->tagCount();
    mapper_->resetAll();
    res.success = true;
    res.message = "reset " + std::to_string(n) + " tags";
  } else {
    res.success = mapper_->resetTag(req.epc);
    res.message = res.success ? "reset " + req.epc : "unknown tag " + req.epc;
  }
  publish();
  return true;
}

}  // namespace rfid_tag_mapper
