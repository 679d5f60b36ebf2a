#include "rfid_sensor_model/ros/BagLearning.h"

#include <nav_msgs/Odometry.h>
#include <rfid_msgs/Inventory.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <cmath>
#include <algorithm>
#include <ctime>
#include <set>
#include <unordered_map>
#include <stdexcept>
#include <unordered_set>

#include "rfid_core/ProgressBar.h"
#include "rfid_sensor_model/TagWorld.h"
#include "rfid_sensor_model/ros/BagTfBuffer.h"
#include "rfid_sensor_model/ros/InventoryConversion.h"

namespace rfid_sensor_model {

namespace {

void openBag(rosbag::Bag& bag, const std::string& path) {
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error(path + ": cannot open bag: " + e.what());
  }
}

std::vector<InventoryRound> readInventories(const std::string& path, const std::string& topic) {
  rosbag::Bag bag;
  openBag(bag, path);
  rosbag::View view(bag, rosbag::TopicQuery(topic));
  std::vector<InventoryRound> rounds;
  rfid_core::ProgressBar progress("reading " + topic, static_cast<long long>(view.size()));
  long long seen = 0;
  for (const rosbag::MessageInstance& m : view) {
    progress.update(++seen);
    const auto msg = m.instantiate<rfid_msgs::Inventory>();
    if (!msg) throw std::runtime_error(path + ": " + topic + " is not rfid_msgs/Inventory");
    InventoryRound round;
    std::string error;
    if (!toInventoryRound(*msg, round, &error)) throw std::runtime_error(path + ": " + topic + ": " + error);
    rounds.push_back(std::move(round));
  }
  if (rounds.empty()) throw std::runtime_error(path + ": no messages on " + topic);
  return rounds;
}

Eigen::Isometry3d toIsometry(const rfid_core::StampedPose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = p.orientation.toRotationMatrix();
  t.translation() = p.position;
  return t;
}

}  // namespace

std::string isoTimestampNow() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buffer[32];
  std::strftime(buffer, sizeof(buffer), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buffer;
}

std::vector<rfid_core::StampedPose> readOdometryTrajectory(const std::string& path, const std::string& topic,
                                                std::string* frame_id) {
  rosbag::Bag bag;
  openBag(bag, path);
  rosbag::View view(bag, rosbag::TopicQuery(topic));
  std::vector<rfid_core::StampedPose> poses;
  for (const rosbag::MessageInstance& m : view) {
    const auto msg = m.instantiate<nav_msgs::Odometry>();
    if (!msg) throw std::runtime_error(path + ": " + topic + " is not nav_msgs/Odometry");
    if (frame_id != nullptr && poses.empty()) *frame_id = msg->header.frame_id;
    rfid_core::StampedPose p;
    p.stamp = msg->header.stamp.toSec();
    const auto& q = msg->pose.pose.orientation;
    p.position = Eigen::Vector3d(msg->pose.pose.position.x, msg->pose.pose.position.y, msg->pose.pose.position.z);
    p.orientation = Eigen::Quaterniond(q.w, q.x, q.y, q.z);
    if (!p.position.allFinite() || !(p.orientation.norm() > 0.5)) {
      throw std::runtime_error(path + ": " + topic + ": invalid pose at " + std::to_string(p.stamp));
    }
    p.orientation.normalize();
    if (!poses.empty() && p.stamp < poses.back().stamp) {
      throw std::runtime_error(path + ": " + topic + ": stamps go backwards at " + std::to_string(p.stamp));
    }
    poses.push_back(p);
  }
  if (poses.empty()) throw std::runtime_error(path + ": no messages on " + topic);
  return poses;
}

AntennaBagLearningReport learnAntennaModelFromBag(const AntennaBagLearningOptions& options,
                                                  AntennaModelLearner& learner) {
  return forEachAntennaObservation(options, [&](const AntennaObservation& o) {
    if (o.extra_rss_sample) {
      learner.addRssSample(o.tag_in_antenna, o.rssi);
    } else {
      learner.add(o.tag_in_antenna, o.detected, o.rssi);
    }
  });
}

AntennaBagLearningReport forEachAntennaObservation(const AntennaBagLearningOptions& options,
                                                   const std::function<void(const AntennaObservation&)>& visit) {
  const TagWorld world = TagWorld::read(options.world);
  std::unordered_set<std::string> excluded;
  for (const auto& epc : options.exclude) {
    const WorldTag* tag = world.find(epc);
    if (tag == nullptr) throw std::runtime_error(options.world + ": --exclude " + epc + " is not a tag of the world");
    excluded.insert(tag->epc);
  }
  const std::vector<InventoryRound> rounds = readInventories(options.bag, options.inventory_topic);
  const BagTfBuffer tf(options.bag);
  std::vector<rfid_core::StampedPose> base_poses;
  if (!options.pose_topic.empty()) {
    std::string frame;
    base_poses = readOdometryTrajectory(options.bag, options.pose_topic, &frame);
    if (frame != world.frame()) {
      throw std::runtime_error(options.bag + ": " + options.pose_topic + " is in frame '" + frame +
                               "', the world's tags in '" + world.frame() + "'");
    }
  }

  AntennaBagLearningReport report;
  std::set<std::string> used_antennas;
  rfid_core::ProgressBar progress("antenna observations", static_cast<long long>(rounds.size()));
  AntennaObservation observation;
  for (const InventoryRound& round : rounds) {
    progress.update(++report.inventories);
    for (const TagReadData& r : round.reads) {
      if (world.find(r.epc) == nullptr) {
        ++report.reads_unknown_tag;
        continue;
      }
      if (excluded.count(r.epc) != 0) ++report.reads_excluded;
    }
    bool used = false;
    const ros::Time stamp(round.stamp);
    Eigen::Isometry3d map_from_base = Eigen::Isometry3d::Identity();
    if (!base_poses.empty()) {
      rfid_core::StampedPose p;
      if (!rfid_core::interpolatePose(base_poses, round.stamp, p)) {
        report.antenna_rounds_without_pose += static_cast<long long>(round.antennas.size());
        continue;
      }
      map_from_base = toIsometry(p);
    }
    for (const std::string& antenna : round.antennas) {
      if (!options.antennas.empty() &&
          std::find(options.antennas.begin(), options.antennas.end(), antenna) == options.antennas.end()) {
        continue;
      }
      Eigen::Isometry3d map_from_antenna;
      std::string error;
      bool ok;
      if (base_poses.empty()) {
        ok = tf.lookup(world.frame(), antenna, stamp, map_from_antenna, &error);
      } else {
        Eigen::Isometry3d base_from_antenna;
        ok = tf.lookup(round.base_frame, antenna, stamp, base_from_antenna, &error);
        map_from_antenna = map_from_base * base_from_antenna;
      }
      if (!ok) {
        ++report.antenna_rounds_without_pose;
        if (report.first_pose_error.empty()) report.first_pose_error = error;
        continue;
      }
      used = true;
      used_antennas.insert(antenna);
      const Eigen::Isometry3d antenna_from_map = map_from_antenna.inverse();
      // A tag read several times by this antenna in one round is one detection; every read is an RSS sample.
      std::vector<const TagReadData*> extra_rss;
      std::unordered_map<std::string, double> first_rssi;
      for (const TagReadData& r : round.reads) {
        if (r.antenna != antenna) continue;
        if (first_rssi.emplace(r.epc, r.rssi).second) continue;
        extra_rss.push_back(&r);
      }
      observation.antenna = &antenna;
      for (const WorldTag& tag : world.tags()) {
        if (excluded.count(tag.epc) != 0) continue;
        const auto it = first_rssi.find(tag.epc);
        observation.tag_in_antenna = antenna_from_map * tag.position;
        observation.detected = it != first_rssi.end();
        observation.rssi = observation.detected ? it->second : 0.0;
        observation.extra_rss_sample = false;
        observation.epc = &tag.epc;
        visit(observation);
      }
      for (const TagReadData* r : extra_rss) {
        const WorldTag* tag = world.find(r->epc);
        if (tag == nullptr || excluded.count(tag->epc) != 0) continue;
        observation.tag_in_antenna = antenna_from_map * tag->position;
        observation.detected = true;
        observation.rssi = r->rssi;
        observation.extra_rss_sample = true;
        observation.epc = &tag->epc;
        visit(observation);
      }
    }
    if (used) ++report.rounds_used;
  }
  progress.finish();
  report.antennas.assign(used_antennas.begin(), used_antennas.end());
  if (report.rounds_used == 0) {
    throw std::runtime_error(options.bag + ": no inventory with an antenna pose" +
                             (report.first_pose_error.empty() ? std::string(" (no queried antenna matched --antennas)")
                                                              : " (tf: " + report.first_pose_error + ")"));
  }
  return report;
}

FingerprintBagLearningReport learnFingerprintModelFromBag(const FingerprintBagLearningOptions& options,
                                                          FingerprintModelLearner& learner) {
  IdDictionary tags, antennas;
  return learnFingerprintModelFromBag(options, learner, tags, antennas);
}

FingerprintBagLearningReport learnFingerprintModelFromBag(const FingerprintBagLearningOptions& options,
                                                          FingerprintModelLearner& learner, IdDictionary& tags,
                                                          IdDictionary& antennas) {
  const std::vector<InventoryRound> rounds = readInventories(options.bag, options.inventory_topic);
  const std::vector<rfid_core::StampedPose> poses =
      options.truth_tum.empty() ? readOdometryTrajectory(options.bag, options.pose_topic) : rfid_core::readTum(options.truth_tum);
  if (poses.empty()) throw std::runtime_error(options.truth_tum + ": no poses");
  FingerprintBagLearningReport report;
  std::vector<rfid_core::StampedPose> odometry;
  if (options.odometry_noise != nullptr) {
    try {
      odometry = readOdometryTrajectory(options.bag, options.odom_topic);
    } catch (const std::runtime_error&) {
      odometry.clear();  // no odometry in this bag: the fingerprint model is learned all the same
    }
    options.odometry_noise->startSequence();
  }
  const auto yaw = [](const rfid_core::StampedPose& s) {
    const Eigen::Matrix3d r = s.orientation.toRotationMatrix();
    return std::atan2(r(1, 0), r(0, 0));
  };
  for (const InventoryRound& round : rounds) {
    ++report.inventories;
    rfid_core::StampedPose p;
    if (!rfid_core::interpolatePose(poses, round.stamp, p)) {
      ++report.without_pose;
      continue;
    }
    rfid_core::StampedPose o;
    if (!odometry.empty() && rfid_core::interpolatePose(odometry, round.stamp, o)) {
      options.odometry_noise->add({p.position.x(), p.position.y(), yaw(p)}, {o.position.x(), o.position.y(), yaw(o)});
      ++report.odometry_steps;
    }
    Fingerprint f;
    f.stamp = round.stamp;
    for (const TagReadData& r : round.reads) {
      if (!options.antennas.empty() &&
          std::find(options.antennas.begin(), options.antennas.end(), r.antenna) == options.antennas.end()) {
        continue;
      }
      const std::uint32_t antenna = antennas.intern(r.antenna);
      if (antenna > 0xFFFF) throw std::runtime_error(options.bag + ": more than 65536 antennas");
      f.keys.push_back(makeTagAntennaKey(tags.intern(r.epc), static_cast<std::uint16_t>(antenna)));
    }
    if (f.keys.empty()) ++report.empty;
    learner.add(std::move(f), p.position.head<2>());
    ++report.fingerprints;
  }
  report.tags = tags.size();
  report.antennas = antennas.size();
  if (report.fingerprints < 2) {
    throw std::runtime_error(options.bag + ": fewer than 2 inventories with a true pose (pose source " +
                             (options.truth_tum.empty() ? options.pose_topic : options.truth_tum) + ")");
  }
  return report;
}

}  // namespace rfid_sensor_model
