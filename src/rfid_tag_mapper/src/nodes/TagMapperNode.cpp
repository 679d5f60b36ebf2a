#include "TagMapperNode.h"

#include <geometry_msgs/TransformStamped.h>
#include <rfid_msgs/TagMap.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <visualization_msgs/MarkerArray.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include <rfid_sensor_model/AntennaModelFile.h>
#include <rfid_sensor_model/ros/InventoryConversion.h>
#include <rfid_core/ros/ParameterReading.h>

#include "IsometryFromMsg.h"
#include "rfid_tag_mapper/TagMapFile.h"
#include "TagMapMessages.h"

namespace rfid_tag_mapper {

namespace {

// Every parameter of the table from the private namespace (rfid_core::readConfig: a missing one keeps its
// default, a bad one stops the node naming it and its allowed range), then the cross checks of validate().
TagMapperParameters readParameters(const ros::NodeHandle& pnh) {
  TagMapperParameters p;
  rfid_core::readConfig(pnh, p);
  if (p.outputs.model_file.empty()) rfid_core::failParam(pnh, "model_file", "is required (an antenna model YAML)");
  return p;
}

}  // namespace

TagMapperNode::TagMapperNode(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), tf_buffer_(ros::Duration(120.0)), tf_listener_(tf_buffer_) {
  // The tf buffer keeps 120 s: a round older than that can never get a pose, so max_age stays below it.
  params_ = readParameters(pnh_);
  const TagMapperParams& p = params_.mapper;
  const TagMapperOutputParams& out = params_.outputs;
  map_frame_ = params_.pipeline.map_frame;
  map_file_ = out.map_file;
  particle_tags_ = out.particle_tags;
  particles_max_points_ = out.particles_max_points;
  marker_scale_sigma_ = out.marker_sigma;
  autosave_period_ = out.autosave_period;

  try {
    pipeline_ = std::make_unique<TagMapperPipeline>(
        p, params_.pipeline,
        std::make_shared<rfid_sensor_model::AntennaModel>(rfid_sensor_model::loadAntennaModel(out.model_file)));
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("rfid_tag_mapper: " << e.what());
    throw;
  }
  mapper_ = &pipeline_->mapper();
  // Built once: the pose queries run per read, and a std::function built per query allocates.
  tf_lookup_ = [this](const std::string& target, const std::string& source, double t) { return tfLookup(target, source, t); };
  odometry_poses_ = pipeline_->odometryPoses(tf_lookup_);
  pipeline_->onDrop([this](const std::string& kind, const std::string& detail, std::uint64_t n) {
    diagnostics_->drop(kind, detail, n);
  });
  ROS_INFO_STREAM("rfid_tag_mapper: " << (p.filter.dims == FilterDims::k2D ? "2" : "3") << "D, " << p.filter.particles
                                      << " particles, KLD " << (p.kld.enabled ? "on" : "off") << ", negative information "
                                      << (p.negative_information ? "on" : "off") << ", shard " << p.shard_index
                                      << "/" << p.shard_count << ", poses from " << params_.pipeline.pose_source
                                      << ", queue of " << params_.pipeline.queue_size << " rounds");
  map_file_keeper_ = std::make_unique<MapFileKeeper>(map_file_);
  for (const auto& line : map_file_keeper_->removeTornTemporaryFiles()) ROS_WARN_STREAM("rfid_tag_mapper: " << line);
  if (out.resume) {
    const bool ok = map_file_keeper_->resume(*mapper_, ros::WallTime::now().toSec());
    if (!map_file_keeper_->resumeStatus().empty()) {
      if (ok) {
        ROS_INFO_STREAM("rfid_tag_mapper: " << map_file_keeper_->resumeStatus());
      } else {
        ROS_ERROR_STREAM("rfid_tag_mapper: " << map_file_keeper_->resumeStatus());
      }
    }
  }
  snapshot_.tags = mapper_->tagCount();
  pipeline_->observeClock(ros::Time::now().toSec(), ros::WallTime::now().toSec());

  diagnostics_ = std::make_unique<rfid_core::NodeDiagnostics>(
      nh_, pnh_, "rfid_tag_mapper", "tag mapper",
      [this](diagnostic_updater::DiagnosticStatusWrapper& stat) { fillDiagnostics(stat); }, out.diagnostics_period);
  for (const auto& kind : TagMapperPipeline::dropKinds()) diagnostics_->declare(kind);

  map_pub_ = nh_.advertise<rfid_msgs::TagMap>("rfid/tag_map", 1, true);
  marker_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("rfid/tag_markers", 1, true);
  particle_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("rfid/tag_particles", 1, true);
  if (pipeline_->amcl()) {
    amcl_sub_ = nh_.subscribe("amcl_pose", 10, &TagMapperNode::onAmclPose, this);
    odom_sub_ = nh_.subscribe("odom", 200, &TagMapperNode::onOdometry, this);
  }
  save_srv_ = pnh_.advertiseService("save_map", &TagMapperNode::saveMapService, this);
  load_srv_ = pnh_.advertiseService("load_map", &TagMapperNode::loadMapService, this);
  reset_srv_ = pnh_.advertiseService("reset_tag", &TagMapperNode::resetTagService, this);
  // Wall timers: the map and the autosave keep coming while sim time is paused, 0 or jumps back.
  publish_timer_ = nh_.createWallTimer(ros::WallDuration(1.0 / out.publish_rate), [this](const ros::WallTimerEvent&) { publish(); });
  if (autosave_period_ > 0.0 && !map_file_.empty()) {
    autosave_timer_ = nh_.createWallTimer(ros::WallDuration(autosave_period_), [this](const ros::WallTimerEvent&) { autosave(); });
  }
  worker_ = std::thread([this] { workerLoop(); });
  // The subscriber has its own queue and thread, so that a burst of inventories only ever meets the
  // bounded queue and never delays the timers and services of the main spinner.
  ros::SubscribeOptions so = ros::SubscribeOptions::create<rfid_msgs::Inventory>(
      "rfid/inventory", 100, [this](const rfid_msgs::Inventory::ConstPtr& msg) { onInventory(msg); },
      ros::VoidPtr(), &inventory_queue_);
  inventory_sub_ = nh_.subscribe(so);
  inventory_spinner_ = std::make_unique<ros::AsyncSpinner>(1, &inventory_queue_);
  inventory_spinner_->start();
}

TagMapperNode::~TagMapperNode() {
  inventory_sub_.shutdown();
  if (inventory_spinner_) inventory_spinner_->stop();
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    stop_ = true;  // the worker processes what is queued without waiting for poses, then ends
  }
  queue_cv_.notify_all();
  if (worker_.joinable()) worker_.join();
  if (autosave_period_ > 0.0 && !map_file_.empty()) {
    std::string message;
    if (saveMap(map_file_, message)) {
      ROS_INFO_STREAM("rfid_tag_mapper: final save: " << message);
    } else {
      ROS_ERROR_STREAM("rfid_tag_mapper: final save: " << message);
    }
  }
  if (diagnostics_) ROS_INFO_STREAM("rfid_tag_mapper: dropped " << diagnostics_->summary());
}

void TagMapperNode::onInventory(const rfid_msgs::Inventory::ConstPtr& msg) {
  rfid_sensor_model::InventoryRound round;
  std::string error;
  if (!rfid_sensor_model::toInventoryRound(*msg, round, &error)) {
    diagnostics_->drop("malformed_inventory", error);
    return;
  }
  const double now = ros::Time::now().toSec();
  long long jumps_before = 0, jumps = 0;
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    jumps_before = pipeline_->stampJumps();
    pipeline_->addRound(std::move(round), now);
    jumps = pipeline_->stampJumps();
  }
  queue_cv_.notify_one();
  if (jumps > jumps_before) {
    ROS_WARN_STREAM_THROTTLE(10.0, "rfid_tag_mapper: inventory stamps jumped back to " << std::to_string(msg->header.stamp.toSec())
                                       << " (" << jumps << " so far); a reset follows only if the clock jumps too");
  }
}

bool TagMapperNode::posesReady(const rfid_sensor_model::InventoryRound& round) {
  std::lock_guard<std::mutex> lock(pose_mutex_);
  return pipeline_->posesReady(round, [this](const std::string& frame, double stamp) {
    return !frame.empty() && tf_buffer_.canTransform(map_frame_, frame, ros::Time(stamp));
  });
}

void TagMapperNode::workerLoop() {
  std::optional<QueuedRound> current;
  while (true) {
    bool forced = false;
    {
      std::unique_lock<std::mutex> lock(queue_mutex_);
      pipeline_->observeClock(ros::Time::now().toSec(), ros::WallTime::now().toSec());
      if (!current) {
        queue_cv_.wait_for(lock, std::chrono::milliseconds(50), [this] { return stop_ || !pipeline_->queue().empty(); });
        if (pipeline_->queue().empty()) {
          if (stop_) break;
          continue;
        }
        current = pipeline_->take();
        worker_busy_ = true;
      }
      forced = pipeline_->queue().mustProcessNow(*current, stop_);
    }
    if (current->reset) {
      resetPoseBuffers(current->reason);
    } else {
      // The clock fields readyToProcess reads are written by this thread only (observeClock above).
      const bool ready = pipeline_->readyToProcess(*current, forced, ros::WallTime::now().toSec(), false) ||
                         posesReady(current->round);
      if (!ready) {
        std::unique_lock<std::mutex> lock(queue_mutex_);
        queue_cv_.wait_for(lock, std::chrono::milliseconds(10));
        continue;
      }
      processOne(current->round);
    }
    {
      std::lock_guard<std::mutex> lock(queue_mutex_);
      processed_seq_ = current->seq;
      worker_busy_ = false;
    }
    current.reset();
    done_cv_.notify_all();
  }
  std::lock_guard<std::mutex> lock(queue_mutex_);
  worker_busy_ = false;
  done_cv_.notify_all();
}

bool TagMapperNode::flushQueue(double timeout) {
  std::unique_lock<std::mutex> lock(queue_mutex_);
  const std::uint64_t target = pipeline_->queue().lastSeq();
  const auto done = [&] { return processed_seq_ >= target || (pipeline_->queue().empty() && !worker_busy_); };
  // First let the rounds finish as they would anyway: their poses may still arrive, and tf_wait or a stalled
  // clock bound the wait. Only if that takes longer than `timeout` are they processed without waiting.
  if (done_cv_.wait_for(lock, std::chrono::duration<double>(timeout), done)) return true;
  pipeline_->queue().flushUpTo(target);
  queue_cv_.notify_all();
  return done_cv_.wait_for(lock, std::chrono::duration<double>(timeout), done);
}

void TagMapperNode::resetPoseBuffers(const std::string& why) {
  ++pose_resets_;
  ROS_WARN_STREAM("rfid_tag_mapper: " << why << ": clearing the pose buffers (reset " << pose_resets_
                                      << "); rounds queued before were processed first");
  tf_buffer_.clear();
  {
    std::lock_guard<std::mutex> lock(pose_mutex_);
    pipeline_->clearPoses();
  }
  std::lock_guard<std::mutex> lock(mapper_mutex_);
  pipeline_->resetStamp();
}

void TagMapperNode::processOne(const rfid_sensor_model::InventoryRound& round) {
  std::vector<std::string> events;
  {
    std::lock_guard<std::mutex> lock(mapper_mutex_);
    events = pipeline_->process(
        round, [this](const std::string& frame, double stamp) { return antennaPose(frame, stamp); },
        [this](const std::string& frame, double stamp) { return antennaOdometryPose(frame, stamp); });
    std::lock_guard<std::mutex> snap(snapshot_mutex_);
    snapshot_.stats = mapper_->stats();
    snapshot_.tags = mapper_->tagCount();
    if (snapshot_.moved_tags.size() != mapper_->movedTags().size()) {
      snapshot_.moved_tags.assign(mapper_->movedTags().begin(), mapper_->movedTags().end());
    }
  }
  for (const auto& event : events) ROS_WARN_STREAM_THROTTLE(1.0, "rfid_tag_mapper: " << event);
}

std::optional<Eigen::Isometry3d> TagMapperNode::tfLookup(const std::string& target, const std::string& source, double t) const {
  try {
    return toIso(tf_buffer_.lookupTransform(target, source, ros::Time(t)).transform);
  } catch (const tf2::TransformException&) {
    return std::nullopt;
  }
}

std::optional<Eigen::Isometry3d> TagMapperNode::antennaPose(const std::string& frame, double stamp) {
  std::lock_guard<std::mutex> lock(pose_mutex_);
  return pipeline_->antennaPose(frame, stamp, tf_lookup_);
}

// The antenna in odom_frame (phase baselines, TagMapperPipeline::odometryPoses).
std::optional<Eigen::Isometry3d> TagMapperNode::antennaOdometryPose(const std::string& frame, double stamp) {
  if (!odometry_poses_) return std::nullopt;
  std::lock_guard<std::mutex> lock(pose_mutex_);
  return odometry_poses_(frame, stamp);
}

void TagMapperNode::onAmclPose(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg) {
  const double t = msg->header.stamp.toSec();
  const Eigen::Isometry3d pose = toIso(msg->pose.pose);
  bool jumped = false;
  {
    std::lock_guard<std::mutex> lock(pose_mutex_);
    jumped = pipeline_->addAmcl(t, pose);
  }
  if (!jumped) return;
  resetPoseBuffers("/amcl_pose time jumped back");
  std::lock_guard<std::mutex> lock(pose_mutex_);
  pipeline_->addAmcl(t, pose);
}

void TagMapperNode::onOdometry(const nav_msgs::Odometry::ConstPtr& msg) {
  const double t = msg->header.stamp.toSec();
  const Eigen::Isometry3d pose = toIso(msg->pose.pose);
  bool jumped = false;
  {
    std::lock_guard<std::mutex> lock(pose_mutex_);
    jumped = pipeline_->addOdometry(t, pose);
  }
  if (!jumped) return;
  resetPoseBuffers("/odom time jumped back");
  std::lock_guard<std::mutex> lock(pose_mutex_);
  pipeline_->addOdometry(t, pose);
}

void TagMapperNode::publish() {
  std::vector<TagEstimate> tags;
  rfid_msgs::TagMap map;
  {
    std::lock_guard<std::mutex> lock(mapper_mutex_);
    tags = mapper_->estimates();
    map.header.stamp = ros::Time(pipeline_->newestStamp());
  }
  map.header.frame_id = map_frame_;
  map.tags.reserve(tags.size());
  for (const auto& t : tags) map.tags.push_back(toMsg(t));
  map_pub_.publish(map);
  if (marker_pub_.getNumSubscribers() > 0) publishMarkers(tags, map.header.stamp);
  if (particle_pub_.getNumSubscribers() > 0 && !particle_tags_.empty()) publishParticles(map.header.stamp);
}

void TagMapperNode::publishMarkers(const std::vector<TagEstimate>& tags, const ros::Time& stamp) {
  marker_pub_.publish(tagMarkers(tags, map_frame_, stamp, marker_scale_sigma_));
}

void TagMapperNode::publishParticles(const ros::Time& stamp) {
  std::vector<std::array<float, 4>> points;  // x, y, z, weight relative to the tag's largest
  {
  std::lock_guard<std::mutex> lock(mapper_mutex_);  // the filters' particles are read in place
  std::vector<std::string> epcs = particle_tags_;
  if (std::find(epcs.begin(), epcs.end(), "*") != epcs.end()) epcs = mapper_->epcs();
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
  std::vector<TagEstimate> tags;
  {
    std::lock_guard<std::mutex> lock(mapper_mutex_);
    tags = mapper_->estimates();
  }
  std::lock_guard<std::mutex> lock(save_mutex_);
  // Temporary file, fsync, rename: a kill leaves the old map whole.
  return map_file_keeper_->save(path, tags, map_frame_, ros::WallTime::now().toSec(), message);
}

void TagMapperNode::autosave() {
  std::string message;
  if (!saveMap(map_file_, message)) ROS_ERROR_STREAM_THROTTLE(60.0, "rfid_tag_mapper: autosave: " << message);
}

void TagMapperNode::fillDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  Snapshot snap;
  {
    std::lock_guard<std::mutex> lock(snapshot_mutex_);
    snap = snapshot_;
  }
  std::size_t queued = 0;
  bool clock_valid = false;
  long long clock_jumps = 0, stamp_jumps = 0;
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    queued = pipeline_->queue().rounds() + (worker_busy_ ? 1 : 0);
    clock_valid = pipeline_->clockValid();
    clock_jumps = pipeline_->clockJumps();
    stamp_jumps = pipeline_->stampJumps();
  }
  stat.add("tags", snap.tags);
  stat.add("rounds_processed", snap.stats.rounds);
  stat.add("reads_processed", snap.stats.reads);
  stat.add("detections_applied", snap.stats.detections_applied);
  stat.add("misses_applied", snap.stats.misses_applied);
  stat.add("reads_nan_rss", snap.stats.reads_nan_rss);
  stat.add("reads_other_shard", snap.stats.reads_other_shard);
  stat.add("reads_filtered_antenna", snap.stats.reads_filtered_antenna);
  stat.add("reinitializations", snap.stats.reinitializations);
  stat.add("tags_moved", snap.moved_tags.size());
  stat.add("moves_detected", snap.stats.moves);
  if (!snap.moved_tags.empty()) {
    std::string list;
    for (std::size_t i = 0; i < snap.moved_tags.size() && i < 20; ++i) list += (i == 0 ? "" : ", ") + snap.moved_tags[i];
    if (snap.moved_tags.size() > 20) list += ", ...";
    stat.add("moved_tags", list);
    stat.mergeSummary(diagnostic_msgs::DiagnosticStatus::WARN,
                      std::to_string(snap.moved_tags.size()) + " tag(s) found moved and re-mapped: " + list);
  }
  stat.add("queue_length", queued);
  stat.add("queue_size", pipeline_->queue().capacity());
  stat.add("clock_valid", clock_valid ? "true" : "false");
  stat.add("time_jumps_clock", clock_jumps);
  stat.add("time_jumps_stamps", stamp_jumps);
  stat.add("pose_resets", pose_resets_.load());
  {
    std::lock_guard<std::mutex> lock(save_mutex_);
    const MapFileKeeper::SaveStats& saves = map_file_keeper_->stats();
    stat.add("map_file", map_file_.empty() ? "(none)" : map_file_);
    stat.add("autosaves", saves.saves);
    stat.add("autosave_failures", saves.failures);
    if (saves.saves > 0) {
      stat.add("last_autosave_wall_time", saves.last_save_wall);
      stat.add("last_autosave_age", ros::WallTime::now().toSec() - saves.last_save_wall);
      stat.add("last_autosave_tags", saves.last_save_tags);
    } else {
      stat.add("last_autosave_wall_time", "never");
      stat.add("last_autosave_age", "never");
      stat.add("last_autosave_tags", 0);
    }
    if (!saves.last_error.empty()) stat.mergeSummary(diagnostic_msgs::DiagnosticStatus::ERROR, "autosave failed: " + saves.last_error);
    const std::string& resume = map_file_keeper_->resumeStatus();
    stat.add("resume", resume.empty() ? "(nothing to resume)" : resume);
  }
  if (!clock_valid) stat.mergeSummary(diagnostic_msgs::DiagnosticStatus::WARN, "waiting for the clock (time is 0)");
}

bool TagMapperNode::saveMapService(rfid_msgs::SaveMap::Request& req, rfid_msgs::SaveMap::Response& res) {
  // Rounds queued before the call (also those still waiting for their poses) belong in the map asked for.
  if (!flushQueue(10.0)) ROS_WARN("rfid_tag_mapper: save_map: the queue did not drain within 20 s; saving what is processed");
  res.success = saveMap(req.path.empty() ? map_file_ : req.path, res.message);
  return true;
}

bool TagMapperNode::loadMapService(rfid_msgs::LoadMap::Request& req, rfid_msgs::LoadMap::Response& res) {
  const std::string path = req.path.empty() ? map_file_ : req.path;
  try {
    if (path.empty()) throw std::runtime_error("no path given and no map_file configured");
    const auto tags = loadTagMap(path);
    int n = 0;
    {
      std::lock_guard<std::mutex> lock(mapper_mutex_);
      n = mapper_->load(tags);
      std::lock_guard<std::mutex> snap(snapshot_mutex_);
      snapshot_.tags = mapper_->tagCount();
    }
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
  {
    std::lock_guard<std::mutex> lock(mapper_mutex_);
    if (req.epc == "*") {
      const std::size_t n = mapper_->tagCount();
      mapper_->resetAll();
      res.success = true;
      res.message = "reset " + std::to_string(n) + " tags";
    } else {
      res.success = mapper_->resetTag(req.epc);
      res.message = res.success ? "reset " + req.epc : "unknown tag " + req.epc;
    }
    std::lock_guard<std::mutex> snap(snapshot_mutex_);
    snapshot_.tags = mapper_->tagCount();
  }
  publish();
  return true;
}

}  // namespace rfid_tag_mapper
