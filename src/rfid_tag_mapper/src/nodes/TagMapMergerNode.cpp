#include "TagMapMergerNode.h"

#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <cmath>

#include <rfid_core/ros/ParameterReading.h>

#include "rfid_tag_mapper/TagMapExport.h"
#include "rfid_tag_mapper/TagMapMergerConfig.h"
#include "TagMapMessages.h"

namespace rfid_tag_mapper {

namespace {

std::string shardTopic(std::string format, int index) {
  const auto at = format.find("{i}");
  if (at != std::string::npos) format.replace(at, 3, std::to_string(index));
  return format;
}

}  // namespace

TagMapMergerNode::TagMapMergerNode(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), tf_listener_(tf_buffer_) {
  TagMapMergerConfig config;
  rfid_core::readConfig(pnh_, config);  // a bad value stops the node naming it and its allowed range
  const int shards = config.shards;
  const std::string& topic_format = config.shard_topic;
  map_frame_ = config.map_frame;
  const double publish_rate = config.publish_rate;
  const std::string& zones_file = config.zones_file;
  stale_after_ = config.stale_after;
  marker_frame_ = config.marker_frame;
  marker_nearest_ = config.marker_nearest;
  marker_epcs_ = config.marker_epcs;
  marker_sigma_ = config.marker_sigma;
  sd_good_ = config.cloud_sd_good;
  sd_bad_ = config.cloud_sd_bad;
  const double diagnostics_period = config.diagnostics_period;
  if (!zones_file.empty()) {
    try {
      zones_ = SiteZones::load(zones_file);
    } catch (const std::exception& e) {
      rfid_core::failParam(pnh_, "zones_file", e.what());
    }
  }
  merger_ = std::make_unique<TagMapMerger>(shards);
  frames_.assign(shards, "");
  for (int i = 0; i < shards; ++i) {
    subs_.push_back(nh_.subscribe<rfid_msgs::TagMap>(shardTopic(topic_format, i), 2,
                                                     [this, i](const rfid_msgs::TagMap::ConstPtr& m) { onShardMap(i, m); }));
  }
  map_pub_ = nh_.advertise<rfid_msgs::TagMap>("rfid/tag_map", 1, true);
  cloud_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("rfid/tag_cloud", 1, true);
  marker_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("rfid/tag_markers", 1, true);
  query_srv_ = pnh_.advertiseService("query_tags", &TagMapMergerNode::onQueryTags, this);
  diagnostics_ = std::make_unique<rfid_core::NodeDiagnostics>(
      nh_, pnh_, "tag_map_merger", "site map", [this](diagnostic_updater::DiagnosticStatusWrapper& s) { status(s); },
      diagnostics_period);
  publish_timer_ = nh_.createWallTimer(ros::WallDuration(1.0 / publish_rate), [this](const ros::WallTimerEvent&) { publish(); });
  ROS_INFO_STREAM("tag_map_merger: " << shards << " shard(s) on " << shardTopic(topic_format, 0)
                  << (shards > 1 ? " ..." : "") << ", " << zones_.zones().size() << " zones");
}

void TagMapMergerNode::onShardMap(int index, const rfid_msgs::TagMap::ConstPtr& msg) {
  std::vector<TagEstimate> tags;
  tags.reserve(msg->tags.size());
  for (const auto& m : msg->tags) tags.push_back(fromMsg(m));
  std::lock_guard<std::mutex> lock(mutex_);
  if (msg->header.frame_id != map_frame_) ++frame_mismatches_;
  frames_[index] = msg->header.frame_id;
  merger_->setShardMap(index, std::move(tags), msg->header.stamp.toSec());
  ++maps_received_;
}

double TagMapMergerNode::now() const {
  // The shards stamp maps and detections in ROS time (sim time on the simulator and on replayed bags).
  const double t = ros::Time::now().toSec();
  return t > 0.0 ? t : merger_->newestStamp();
}

void TagMapMergerNode::publish() {
  std::vector<TagEstimate> tags;
  rfid_msgs::TagMap map;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    tags = merger_->merged();
    map.header.stamp = ros::Time(std::max(0.0, merger_->newestStamp()));
  }
  map.header.frame_id = map_frame_;
  map.tags.reserve(tags.size());
  for (const auto& t : tags) map.tags.push_back(toMsg(t));
  map_pub_.publish(map);
  ++maps_published_;
  if (cloud_pub_.getNumSubscribers() > 0) publishCloud(tags, map.header.stamp);
  if (marker_pub_.getNumSubscribers() > 0) publishMarkers(tags, map.header.stamp);
}

void TagMapMergerNode::publishCloud(const std::vector<TagEstimate>& tags, const ros::Time& stamp) {
  // One point per tag: rviz draws 10^5 points at frame rate where 10^5 markers stall it. Colour: green at
  // sd_xy <= cloud_sd_good through yellow to red at >= cloud_sd_bad; field sd_xy for rviz's Intensity.
  sensor_msgs::PointCloud2 cloud;
  cloud.header.frame_id = map_frame_;
  cloud.header.stamp = stamp;
  sensor_msgs::PointCloud2Modifier mod(cloud);
  mod.setPointCloud2Fields(5, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1, sensor_msgs::PointField::FLOAT32,
                           "z", 1, sensor_msgs::PointField::FLOAT32, "rgb", 1, sensor_msgs::PointField::FLOAT32,
                           "sd_xy", 1, sensor_msgs::PointField::FLOAT32);
  mod.resize(tags.size());
  sensor_msgs::PointCloud2Iterator<float> x(cloud, "x"), y(cloud, "y"), z(cloud, "z"), sd(cloud, "sd_xy");
  sensor_msgs::PointCloud2Iterator<std::uint8_t> r(cloud, "rgb");  // b, g, r, a bytes of the packed float
  for (const auto& t : tags) {
    const double s = horizontalSd(t.covariance);
    const double f = std::clamp((s - sd_good_) / (sd_bad_ - sd_good_), 0.0, 1.0);
    *x = static_cast<float>(t.position.x());
    *y = static_cast<float>(t.position.y());
    *z = static_cast<float>(t.position.z());
    *sd = static_cast<float>(s);
    r[0] = 0;                                                      // b
    r[1] = static_cast<std::uint8_t>(255.0 * std::min(1.0, 2.0 * (1.0 - f)));  // g
    r[2] = static_cast<std::uint8_t>(255.0 * std::min(1.0, 2.0 * f));          // r
    r[3] = 255;
    ++x, ++y, ++z, ++sd, ++r;
  }
  cloud_pub_.publish(cloud);
}

void TagMapMergerNode::publishMarkers(const std::vector<TagEstimate>& tags, const ros::Time& stamp) {
  // Ellipsoids for the selected EPCs and the marker_nearest tags nearest marker_frame (the robot).
  std::vector<TagEstimate> chosen;
  for (const auto& epc : marker_epcs_) {
    if (const TagEstimate* t = findTag(tags, epc)) chosen.push_back(*t);
  }
  if (marker_nearest_ > 0 && !tags.empty()) {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    try {
      const auto tf = tf_buffer_.lookupTransform(map_frame_, marker_frame_, ros::Time(0));
      centre = Eigen::Vector3d(tf.transform.translation.x, tf.transform.translation.y, tf.transform.translation.z);
    } catch (const tf2::TransformException&) {
      // No robot pose (yet): the tags nearest the map origin.
    }
    std::vector<std::pair<double, std::size_t>> by_distance;
    by_distance.reserve(tags.size());
    for (std::size_t i = 0; i < tags.size(); ++i) {
      by_distance.emplace_back((tags[i].position - centre).head<2>().squaredNorm(), i);
    }
    const std::size_t k = std::min<std::size_t>(marker_nearest_, by_distance.size());
    std::partial_sort(by_distance.begin(), by_distance.begin() + k, by_distance.end());
    for (std::size_t j = 0; j < k; ++j) {
      const TagEstimate& t = tags[by_distance[j].second];
      if (std::find(marker_epcs_.begin(), marker_epcs_.end(), t.epc) == marker_epcs_.end()) chosen.push_back(t);
    }
  }
  marker_pub_.publish(tagMarkers(chosen, map_frame_, stamp, marker_sigma_));
}

bool TagMapMergerNode::onQueryTags(rfid_msgs::QueryTags::Request& req, rfid_msgs::QueryTags::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto& tags = merger_->merged();
  if (!req.epc.empty()) {
    if (const TagEstimate* t = findTag(tags, req.epc)) res.tags.push_back(toMsg(*t));
    res.message = "EPC " + req.epc + ": " + (res.tags.empty() ? "not in the map" : "found") + " (" +
                  std::to_string(tags.size()) + " tags)";
    return true;
  }
  const Eigen::Vector3d lo(req.box_min.x, req.box_min.y, req.box_min.z), hi(req.box_max.x, req.box_max.y, req.box_max.z);
  for (const auto& t : tagsInBox(tags, lo, hi)) res.tags.push_back(toMsg(t));
  res.message = std::to_string(res.tags.size()) + " of " + std::to_string(tags.size()) + " tags in the box";
  return true;
}

void TagMapMergerNode::status(diagnostic_updater::DiagnosticStatusWrapper& s) {
  std::lock_guard<std::mutex> lock(mutex_);
  const SiteSummary sum = merger_->summarize(zones_, now(), stale_after_);
  s.add("tags", sum.tags);
  s.add("converged", sum.converged);
  s.add("moved", sum.moved);
  s.add("shards", sum.shards);
  s.add("shards_reporting", sum.shards_reporting);
  for (int i = 0; i < merger_->shards(); ++i) {
    s.add("shard_" + std::to_string(i) + "_stamp", merger_->hasShard(i) ? std::to_string(merger_->shardStamp(i)) : "never");
  }
  s.add("duplicate_epcs", sum.duplicate_epcs);
  s.add("stale_after", stale_after_);
  s.add("not_seen_recently", sum.not_seen_recently);
  std::string listed;
  for (const auto& e : sum.not_seen_recently_epcs) listed += (listed.empty() ? "" : " ") + e;
  s.add("not_seen_recently_epcs", listed);
  s.add("last_seen_unknown", sum.last_seen_unknown);
  for (const auto& [name, n] : sum.per_zone) s.add("zone/" + name, n);
  if (!zones_.zones().empty()) s.add("outside_zones", sum.outside_zones);
  s.add("maps_received", maps_received_);
  s.add("maps_published", maps_published_);
  s.add("frame_mismatches", frame_mismatches_);
  if (sum.shards_reporting < sum.shards) {
    s.summary(diagnostic_msgs::DiagnosticStatus::WARN, std::to_string(sum.shards - sum.shards_reporting) +
                                                           " shard(s) have not sent a map");
  } else if (sum.duplicate_epcs > 0 || frame_mismatches_ > 0) {
    s.summary(diagnostic_msgs::DiagnosticStatus::WARN, "EPCs in several shards or shard maps in another frame");
  } else {
    s.summary(diagnostic_msgs::DiagnosticStatus::OK, std::to_string(sum.tags) + " tags from " +
                                                         std::to_string(sum.shards) + " shard(s)");
  }
}

}  // namespace rfid_tag_mapper
