#include "TagMapperNode.h"

#include <geometry_msgs/TransformStamped.h>
#include <rfid_msgs/TagMap.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <visualization_msgs/MarkerArray.h>

#include <signal.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <rfid_sensor_model/AntennaModelFile.h>
#include <rfid_sensor_model/ros/InventoryConversion.h>
#include <rfid_core/ros/ParamCheck.h>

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
  using rfid_core::readParam;
  using rfid_core::readParamChoice;
  TagMapperParams p;
  const std::string dims = rfid_core::readParamChoice(pnh_, "dims", "3", {"2", "3"});
  p.filter.dims = dims == "2" ? FilterDims::k2D : FilterDims::k3D;
  p.filter.particles = rfid_core::readParam(pnh_, "particles", dims == "2" ? 1000 : 13000, 1, 10000000);
  p.filter.z_min = rfid_core::readParam(pnh_, "z_min", 0.0, -100.0, 100.0);
  p.filter.z_max = rfid_core::readParam(pnh_, "z_max", 3.0, p.filter.z_min, 100.0);
  p.filter.z_levels = rfid_core::readParam(pnh_, "z_levels", 0, 0, 1000);
  p.filter.fixed_height = rfid_core::readParam(pnh_, "fixed_height", 1.0, -100.0, 100.0);
  p.filter.init_range = rfid_core::readParam(pnh_, "init_range", 0.0, 0.0, 1000.0);
  p.filter.collapse_detections = rfid_core::readParam(pnh_, "collapse_detections", 3, 1, 1000);
  p.filter.compact_enabled = rfid_core::readParam(pnh_, "compact/enabled", true);
  p.filter.converge_std = rfid_core::readParam(pnh_, "compact/converge_std", 0.15, 1e-3, 10.0);
  p.filter.converge_min_detections = rfid_core::readParam(pnh_, "compact/min_detections", 30, 1, 1000000);
  p.filter.disagree_p_detect = rfid_core::readParam(pnh_, "compact/disagree_p_detect", 0.05, 0.0, 0.99);
  p.filter.expand_after = rfid_core::readParam(pnh_, "compact/expand_after", 2, 1, 1000);
  p.filter.expand_particles = rfid_core::readParam(pnh_, "compact/expand_particles", 3000, 1, 10000000);
  p.filter.expand_inflation = rfid_core::readParam(pnh_, "compact/expand_inflation", 3.0, 1.0, 100.0);
  p.kld.enabled = rfid_core::readParam(pnh_, "kld/enabled", true);
  p.kld.delta = rfid_core::readParam(pnh_, "kld/delta", 0.01, 1e-9, 0.5);
  p.kld.epsilon = rfid_core::readParam(pnh_, "kld/epsilon", 0.01, 1e-6, 1.0);
  p.kld.bin_size = rfid_core::readParam(pnh_, "kld/bin_size", 0.5, 0.01, 100.0);
  p.kld.k_min = rfid_core::readParam(pnh_, "kld/k_min", 1000, 1, 10000000);
  p.kld.n_max = rfid_core::readParam(pnh_, "kld/n_max", 300000, 1, 100000000);
  p.negative_information = rfid_core::readParam(pnh_, "negative_information", true);
  p.likelihood_exponent = rfid_core::readParam(pnh_, "likelihood_exponent", 1.0, 1e-3, 1.0);
  p.min_update_distance = rfid_core::readParam(pnh_, "min_update_distance", 0.0, 0.0, 100.0);
  const std::string update = rfid_core::readParamChoice(pnh_, "update", "decorrelated", {"decorrelated", "paper"});
  p.update = update == "paper" ? UpdateRule::kPaper : UpdateRule::kDecorrelated;
  p.decorrelation_length = rfid_core::readParam(pnh_, "decorrelation_length", 2.0, 1e-3, 100.0);
  p.decorrelation_angle = rfid_core::readParam(pnh_, "decorrelation_angle", 0.5, 1e-3, 10.0);
  p.spread_floor_cells = rfid_core::readParam(pnh_, "spread_floor", 6.0, 0.0, 10.0);
  p.filter.moved_after = rfid_core::readParam(pnh_, "moved/after", 3.0, 0.0, 1e6);
  p.filter.moved_p_detect = rfid_core::readParam(pnh_, "moved/p_detect", 0.01, 0.0, 0.99);
  p.filter.moved_min_detections = rfid_core::readParam(pnh_, "moved/min_detections", 30, 1, 1000000);
  p.filter.moved_max_std = rfid_core::readParam(pnh_, "moved/max_std", 1.0, 1e-3, 100.0);
  p.shard_count = rfid_core::readParam(pnh_, "shard_count", 1, 1, 100000);
  p.shard_index = rfid_core::readParam(pnh_, "shard_index", 0, 0, p.shard_count - 1);
  p.threads = rfid_core::readParam(pnh_, "threads", 1, 1, 64);
  p.batch_rounds = 1;
  p.seed = static_cast<std::uint64_t>(rfid_core::readParam(pnh_, "seed", 0, 0, 2147483647));
  p.rss_min = rfid_core::readParam(pnh_, "rss_min", -100.0, -200.0, 50.0);
  p.rss_max = rfid_core::readParam(pnh_, "rss_max", 0.0, p.rss_min, 50.0);
  p.antennas = rfid_core::readParam(pnh_, "antennas", std::vector<std::string>{});
  map_frame_ = rfid_core::readParam<std::string>(pnh_, "map_frame", "map");
  if (map_frame_.empty()) rfid_core::failParam(pnh_, "map_frame", "must not be empty");
  base_frame_ = rfid_core::readParam<std::string>(pnh_, "base_frame", "base_link");
  if (base_frame_.empty()) rfid_core::failParam(pnh_, "base_frame", "must not be empty");
  pose_source_ = rfid_core::readParamChoice(pnh_, "pose_source", "tf", {"tf", "amcl"});
  tf_wait_ = rfid_core::readParam(pnh_, "tf_wait", 0.5, 0.0, 10.0);
  queue_size_ = static_cast<std::size_t>(rfid_core::readParam(pnh_, "queue_size", 200, 1, 1000000));
  max_future_ = rfid_core::readParam(pnh_, "max_future", 5.0, 0.0, 3600.0);
  // The tf buffer keeps 120 s: a round older than that can never get a pose, so max_age stays below it.
  max_age_ = rfid_core::readParam(pnh_, "max_age", 60.0, 0.0, 110.0);
  const double jump_tolerance = rfid_core::readParam(pnh_, "time_jump_tolerance", 1.0, 0.0, 3600.0);
  stalled_clock_wait_ = rfid_core::readParam(pnh_, "stalled_clock_wait", 1.0, 0.05, 60.0);
  map_file_ = rfid_core::readParam<std::string>(pnh_, "map_file", "");
  particle_tags_ = rfid_core::readParam(pnh_, "particle_tags", std::vector<std::string>{"*"});
  particles_max_points_ = rfid_core::readParam(pnh_, "particles_max_points", 50000, 0, 10000000);
  marker_scale_sigma_ = rfid_core::readParam(pnh_, "marker_sigma", 2.0, 0.1, 10.0);
  const double publish_rate = rfid_core::readParam(pnh_, "publish_rate", 1.0, 0.01, 100.0);
  autosave_period_ = rfid_core::readParam(pnh_, "autosave_period", 30.0, 0.0, 86400.0);
  const bool resume = rfid_core::readParam(pnh_, "resume", true);
  const double diagnostics_period = rfid_core::readParam(pnh_, "diagnostics_period", 1.0, 0.05, 60.0);
  const std::string model_file = rfid_core::readParam<std::string>(pnh_, "model_file", "");
  if (model_file.empty()) rfid_core::failParam(pnh_, "model_file", "is required (an antenna model YAML)");
  stamp_jumps_ = rfid_core::TimeJumpDetector(jump_tolerance);
  clock_jumps_ = rfid_core::TimeJumpDetector(jump_tolerance);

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
                                      << "/" << p.shard_count << ", poses from " << pose_source_ << ", queue of "
                                      << queue_size_ << " rounds");
  if (!map_file_.empty()) removeTornTemporaryFiles();
  if (resume && !map_file_.empty() && std::ifstream(map_file_).good()) {
    try {
      const int n = mapper_->load(loadTagMap(map_file_));
      resume_status_ = "resumed " + std::to_string(n) + " tags from " + map_file_;
      ROS_INFO_STREAM("rfid_tag_mapper: " << resume_status_);
    } catch (const std::exception& e) {
      // Autosave would overwrite the file with the new, empty map: keep it for the user instead.
      const std::string aside = map_file_ + ".unreadable." + std::to_string(static_cast<long long>(ros::WallTime::now().toSec()));
      const bool moved = std::rename(map_file_.c_str(), aside.c_str()) == 0;
      resume_status_ = std::string("cannot resume: ") + e.what() + (moved ? "; moved it to " + aside : "") + " (started empty)";
      ROS_ERROR_STREAM("rfid_tag_mapper: " << resume_status_);
    }
  }
  snapshot_.tags = mapper_->tagCount();
  last_clock_change_ = ros::WallTime::now();

  diagnostics_ = std::make_unique<rfid_core::NodeDiagnostics>(
      nh_, pnh_, "rfid_tag_mapper", "tag mapper",
      [this](diagnostic_updater::DiagnosticStatusWrapper& stat) { fillDiagnostics(stat); }, diagnostics_period);
  for (const char* kind : {"malformed_inventory", "queue_overflow", "future_round", "stale_round", "future_read",
                           "stale_read", "unknown_antenna", "no_pose", "bad_rss"}) {
    diagnostics_->declare(kind);
  }

  map_pub_ = nh_.advertise<rfid_msgs::TagMap>("rfid/tag_map", 1, true);
  marker_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("rfid/tag_markers", 1, true);
  particle_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("rfid/tag_particles", 1, true);
  if (pose_source_ == "amcl") {
    amcl_sub_ = nh_.subscribe("amcl_pose", 10, &TagMapperNode::amclCallback, this);
    odom_sub_ = nh_.subscribe("odom", 200, &TagMapperNode::odomCallback, this);
  }
  save_srv_ = pnh_.advertiseService("save_map", &TagMapperNode::saveMapService, this);
  load_srv_ = pnh_.advertiseService("load_map", &TagMapperNode::loadMapService, this);
  reset_srv_ = pnh_.advertiseService("reset_tag", &TagMapperNode::resetTagService, this);
  // Wall timers: the map and the autosave keep coming while sim time is paused, 0 or jumps back.
  publish_timer_ = nh_.createWallTimer(ros::WallDuration(1.0 / publish_rate), [this](const ros::WallTimerEvent&) { publish(); });
  if (autosave_period_ > 0.0 && !map_file_.empty()) {
    autosave_timer_ = nh_.createWallTimer(ros::WallDuration(autosave_period_), [this](const ros::WallTimerEvent&) { autosave(); });
  }
  worker_ = std::thread([this] { workerLoop(); });
  // The subscriber has its own queue and thread, so that a burst of inventories only ever meets the
  // bounded queue and never delays the timers and services of the main spinner.
  ros::SubscribeOptions so = ros::SubscribeOptions::create<rfid_msgs::Inventory>(
      "rfid/inventory", 100, [this](const rfid_msgs::Inventory::ConstPtr& msg) { inventoryCallback(msg); },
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

void TagMapperNode::inventoryCallback(const rfid_msgs::Inventory::ConstPtr& msg) {
  const double stamp = msg->header.stamp.toSec();
  const double now = ros::Time::now().toSec();
  const bool clock_ok = std::isfinite(now) && now > 0.0;
  rfid_msgs::Inventory::ConstPtr use = msg;
  if (stamp > 0.0 && clock_ok) {  // a zero stamp is refused as malformed by the worker
    if (stamp > now + max_future_) {
      diagnostics_->drop("future_round", "stamp " + std::to_string(stamp) + " is " + std::to_string(stamp - now) +
                                             " s ahead of the clock (max_future " + std::to_string(max_future_) + ")");
      return;
    }
    if (max_age_ > 0.0 && stamp < now - max_age_) {
      diagnostics_->drop("stale_round", "stamp " + std::to_string(stamp) + " is " + std::to_string(now - stamp) +
                                            " s old (max_age " + std::to_string(max_age_) + ")");
      return;
    }
    // Reads with their own stamp: the same limits, read by read (copy only when one fails).
    std::uint64_t future = 0, stale = 0;
    for (const auto& r : msg->reads) {
      const double t = r.stamp.toSec();
      if (t <= 0.0) continue;
      future += t > now + max_future_;
      stale += max_age_ > 0.0 && t < now - max_age_;
    }
    if (future + stale > 0) {
      auto copy = boost::make_shared<rfid_msgs::Inventory>(*msg);
      copy->reads.clear();
      for (const auto& r : msg->reads) {
        const double t = r.stamp.toSec();
        if (t > 0.0 && (t > now + max_future_ || (max_age_ > 0.0 && t < now - max_age_))) continue;
        copy->reads.push_back(r);
      }
      if (future > 0) diagnostics_->drop("future_read", "read stamps ahead of the clock by more than max_future", future);
      if (stale > 0) diagnostics_->drop("stale_read", "read stamps older than max_age", stale);
      use = copy;
    }
  }
  // Stamps going back while the clock does not (readers with unsynchronised clocks, a delayed reader) are
  // reported but reset nothing: tf still holds the poses of those stamps, and clearing it would cost the
  // poses of every following round. A clock going back resets (watchClock); rounds too old are stale above.
  if (stamp > 0.0 && stamp_jumps_.observe(stamp) == rfid_core::TimeJumpDetector::Result::kJumpBack) {
    ++stamp_jump_count_;
    ROS_WARN_STREAM_THROTTLE(10.0, "rfid_tag_mapper: inventory stamps jumped back to " << std::to_string(stamp)
                                       << " (" << stamp_jump_count_ << " so far); a reset follows only if the clock jumps too");
  }
  std::uint64_t overflow = 0;
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    Item item;
    item.msg = use;
    item.seq = next_seq_++;
    queue_.push_back(std::move(item));
    ++rounds_queued_;
    // Full: the oldest round goes (reset markers stay, they separate two time lines).
    while (rounds_queued_ > queue_size_) {
      auto it = std::find_if(queue_.begin(), queue_.end(), [](const Item& i) { return !i.reset; });
      queue_.erase(it);
      --rounds_queued_;
      ++overflow;
    }
  }
  queue_cv_.notify_one();
  if (overflow > 0) {
    diagnostics_->drop("queue_overflow", "more than queue_size = " + std::to_string(queue_size_) +
                                             " rounds wait; dropped the oldest", overflow);
  }
}

void TagMapperNode::watchClock() {
  const double now = ros::Time::now().toSec();
  if (now != last_clock_) {
    last_clock_ = now;
    last_clock_change_ = ros::WallTime::now();
  }
  const auto r = clock_jumps_.observe(now);
  clock_valid_ = r != rfid_core::TimeJumpDetector::Result::kInvalid;
  if (r == rfid_core::TimeJumpDetector::Result::kJumpBack) {
    ++clock_jump_count_;
    std::lock_guard<std::mutex> lock(queue_mutex_);
    Item marker;
    marker.reset = true;
    marker.seq = next_seq_++;
    marker.reason = "the clock jumped back to " + std::to_string(now);
    queue_.push_back(std::move(marker));
    ++markers_queued_;
  }
}

bool TagMapperNode::poseReady(const rfid_msgs::Inventory& msg) {
  if (msg.antennas.empty() || msg.header.stamp.isZero()) return true;  // malformed: counted at once
  if (pose_source_ == "amcl") {
    std::lock_guard<std::mutex> lock(pose_mutex_);
    return !odom_.empty() && odom_.back().stamp >= msg.header.stamp.toSec();
  }
  for (const auto& frame : msg.antennas) {
    if (frame.empty() || !tf_buffer_.canTransform(map_frame_, frame, msg.header.stamp)) return false;
  }
  return true;
}

void TagMapperNode::workerLoop() {
  std::optional<Item> current;
  while (true) {
    watchClock();
    bool forced = false;
    {
      std::unique_lock<std::mutex> lock(queue_mutex_);
      if (!current) {
        queue_cv_.wait_for(lock, std::chrono::milliseconds(50), [this] { return stop_ || !queue_.empty(); });
        if (queue_.empty()) {
          if (stop_) break;
          continue;
        }
        current = std::move(queue_.front());
        queue_.pop_front();
        if (current->reset) {
          --markers_queued_;
        } else {
          --rounds_queued_;
        }
        worker_busy_ = true;
      }
      // Rounds before a time jump, before a flush (save_map, shutdown) or at the end of a bag do not wait
      // for poses any longer: they are processed now (what has no pose is counted), not lost.
      forced = stop_ || current->seq <= flush_seq_ || markers_queued_ > 0;
    }
    if (current->reset) {
      resetPoseBuffers(current->reason);
    } else {
      const auto& msg = *current->msg;
      const double stamp = msg.header.stamp.toSec();
      const double now = ros::Time::now().toSec();
      const bool stalled = (ros::WallTime::now() - last_clock_change_).toSec() > stalled_clock_wait_;
      const bool ready = forced || stalled || (clock_valid_ && now - stamp > tf_wait_) || poseReady(msg);
      if (!ready) {
        std::unique_lock<std::mutex> lock(queue_mutex_);
        queue_cv_.wait_for(lock, std::chrono::milliseconds(10));
        continue;
      }
      processOne(msg);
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
  const std::uint64_t target = next_seq_ - 1;
  const auto done = [&] { return processed_seq_ >= target || (queue_.empty() && !worker_busy_); };
  // First let the rounds finish as they would anyway: their poses may still arrive, and tf_wait or a stalled
  // clock bound the wait. Only if that takes longer than `timeout` are they processed without waiting.
  if (done_cv_.wait_for(lock, std::chrono::duration<double>(timeout), done)) return true;
  flush_seq_ = std::max(flush_seq_, target);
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
    odom_.clear();
    amcl_.clear();
  }
  std::lock_guard<std::mutex> lock(mapper_mutex_);
  newest_stamp_ = 0.0;
}

void TagMapperNode::processOne(const rfid_msgs::Inventory& msg) {
  rfid_sensor_model::InventoryRound round;
  std::string error;
  if (!rfid_sensor_model::toInventoryRound(msg, round, &error)) {
    diagnostics_->drop("malformed_inventory", error);
    return;
  }
  RoundStatus s;
  std::vector<std::string> events;
  {
    std::lock_guard<std::mutex> lock(mapper_mutex_);
    newest_stamp_ = std::max(newest_stamp_, round.stamp);
    s = mapper_->processRound(round, [this](const std::string& frame, double stamp) { return antennaPose(frame, stamp); });
    events = mapper_->takeEvents();
    std::lock_guard<std::mutex> snap(snapshot_mutex_);
    snapshot_.stats = mapper_->stats();
    snapshot_.tags = mapper_->tagCount();
    if (snapshot_.moved_tags.size() != mapper_->movedTags().size()) {
      snapshot_.moved_tags.assign(mapper_->movedTags().begin(), mapper_->movedTags().end());
    }
  }
  if (s.unknown_antenna) diagnostics_->drop("unknown_antenna", "reads from antennas without a model", s.unknown_antenna);
  if (s.no_pose) diagnostics_->drop("no_pose", "reads without an antenna pose near their stamp", s.no_pose);
  if (s.bad_rss) diagnostics_->drop("bad_rss", "reads with RSS outside [rss_min, rss_max] or infinite", s.bad_rss);
  for (const auto& event : events) ROS_WARN_STREAM_THROTTLE(1.0, "rfid_tag_mapper: " << event);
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

std::optional<Eigen::Isometry3d> TagMapperNode::basePoseFromAmcl(double stamp) {
  // map->base(t) = amcl(t_a) * odom(t_a)^-1 * odom(t), t_a the newest AMCL update not after t.
  std::lock_guard<std::mutex> lock(pose_mutex_);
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
  bool jumped = false;
  {
    std::lock_guard<std::mutex> lock(pose_mutex_);
    jumped = !amcl_.empty() && t < amcl_.back().stamp;
  }
  if (jumped) resetPoseBuffers("/amcl_pose time jumped back");
  std::lock_guard<std::mutex> lock(pose_mutex_);
  amcl_.push_back({t, toIso(msg->pose.pose)});
  while (amcl_.size() > 50) amcl_.pop_front();
}

void TagMapperNode::odomCallback(const nav_msgs::Odometry::ConstPtr& msg) {
  const double t = msg->header.stamp.toSec();
  bool jumped = false;
  {
    std::lock_guard<std::mutex> lock(pose_mutex_);
    jumped = !odom_.empty() && t < odom_.back().stamp;
  }
  if (jumped) resetPoseBuffers("/odom time jumped back");
  std::lock_guard<std::mutex> lock(pose_mutex_);
  odom_.push_back({t, toIso(msg->pose.pose)});
  while (!odom_.empty() && odom_.front().stamp < t - 60.0) odom_.pop_front();
}

void TagMapperNode::publish() {
  std::vector<TagEstimate> tags;
  rfid_msgs::TagMap map;
  {
    std::lock_guard<std::mutex> lock(mapper_mutex_);
    tags = mapper_->estimates();
    map.header.stamp = ros::Time(newest_stamp_);
  }
  map.header.frame_id = map_frame_;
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
    e.moved = t.moves > 0;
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
  const bool own_file = path == map_file_;
  try {
    saveTagMap(path, tags, map_frame_);  // temporary file, fsync, rename: a kill leaves the old map whole
    message = "wrote " + std::to_string(tags.size()) + " tags to " + path;
    if (own_file) {
      last_save_ = ros::WallTime::now();
      last_save_tags_ = tags.size();
      ++saves_;
      last_save_error_.clear();
    }
    return true;
  } catch (const std::exception& e) {
    message = e.what();
    if (own_file) {
      ++save_failures_;
      last_save_error_ = message;
    }
    return false;
  }
}

void TagMapperNode::autosave() {
  std::string message;
  if (!saveMap(map_file_, message)) ROS_ERROR_STREAM_THROTTLE(60.0, "rfid_tag_mapper: autosave: " << message);
}

void TagMapperNode::removeTornTemporaryFiles() {
  // rfid_core::writeFileAtomically writes <map_file>.tmp.<pid>; one left behind was being written when its process died,
  // so it is never loaded. Those of dead processes are removed, anything else with that prefix is only named.
  namespace fs = std::filesystem;
  const fs::path map_path(map_file_);
  const fs::path folder = map_path.has_parent_path() ? map_path.parent_path() : fs::path(".");
  const std::string prefix = map_path.filename().string() + ".tmp";
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string suffix = name.size() > prefix.size() + 1 ? name.substr(prefix.size() + 1) : "";
    const bool numeric = !suffix.empty() && std::all_of(suffix.begin(), suffix.end(), [](char c) { return c >= '0' && c <= '9'; });
    const bool dead = numeric && suffix.size() < 10 && ::kill(static_cast<pid_t>(std::stol(suffix)), 0) != 0 && errno == ESRCH;
    if (dead && fs::remove(it->path(), ec)) {
      ROS_WARN_STREAM("rfid_tag_mapper: removed " << it->path().string()
                      << ", a temporary map file of a process that died while saving (not loaded)");
    } else {
      ROS_WARN_STREAM("rfid_tag_mapper: ignoring " << it->path().string() << " (not the map file; not loaded)");
    }
  }
}

void TagMapperNode::fillDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  Snapshot snap;
  {
    std::lock_guard<std::mutex> lock(snapshot_mutex_);
    snap = snapshot_;
  }
  std::size_t queued = 0;
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    queued = rounds_queued_ + (worker_busy_ ? 1 : 0);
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
  stat.add("queue_size", queue_size_);
  stat.add("clock_valid", clock_valid_ ? "true" : "false");
  stat.add("time_jumps_clock", clock_jump_count_.load());
  stat.add("time_jumps_stamps", stamp_jump_count_.load());
  stat.add("pose_resets", pose_resets_.load());
  {
    std::lock_guard<std::mutex> lock(save_mutex_);
    stat.add("map_file", map_file_.empty() ? "(none)" : map_file_);
    stat.add("autosaves", saves_);
    stat.add("autosave_failures", save_failures_);
    if (saves_ > 0) {
      stat.add("last_autosave_wall_time", last_save_.toSec());
      stat.add("last_autosave_age", (ros::WallTime::now() - last_save_).toSec());
      stat.add("last_autosave_tags", last_save_tags_);
    } else {
      stat.add("last_autosave_wall_time", "never");
      stat.add("last_autosave_age", "never");
      stat.add("last_autosave_tags", 0);
    }
    if (!last_save_error_.empty()) stat.mergeSummary(diagnostic_msgs::DiagnosticStatus::ERROR, "autosave failed: " + last_save_error_);
    stat.add("resume", resume_status_.empty() ? "(nothing to resume)" : resume_status_);
  }
  if (!clock_valid_) stat.mergeSummary(diagnostic_msgs::DiagnosticStatus::WARN, "waiting for the clock (time is 0)");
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
