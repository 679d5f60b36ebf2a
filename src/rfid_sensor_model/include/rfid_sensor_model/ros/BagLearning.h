// Reading training bags for the two learned models (library rfid_sensor_model_ros); the CLIs
// learn_antenna_model and learn_fingerprint_model are thin wrappers around these functions.
// Topics as in doc/CONTRACTS.md: /rfid/inventory (rfid_msgs/Inventory), /tf, /tf_static, and a pose topic
// (nav_msgs/Odometry, e.g. /ground_truth/odom) or tf for the robot's pose in the map.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "rfid_sensor_model/AntennaModelLearner.h"
#include "rfid_sensor_model/FingerprintModelLearner.h"
#include "rfid_sensor_model/OdometryNoiseLearner.h"
#include "rfid_core/TumTrajectory.h"

namespace rfid_sensor_model {

struct AntennaBagLearningOptions {
  std::string bag;
  std::string world;                    // reference tags (world file)
  std::string inventory_topic = "/rfid/inventory";
  // Empty: the antenna pose is tf <world frame> -> <antenna> at the inventory stamp (the robot's own
  // localization, as Liu et al. learned with MCL poses). Else a nav_msgs/Odometry topic in the world
  // frame (e.g. /ground_truth/odom) gives the base pose, and tf gives base -> antenna.
  std::string pose_topic;
  std::vector<std::string> antennas;    // empty: every antenna the inventories query
  std::vector<std::string> exclude;     // EPCs left out (validation of a tag with a model of the others)
  AntennaModelLearnerParams params;
};

struct AntennaBagLearningReport {
  long long inventories = 0;           // rounds read
  long long rounds_used = 0;           // rounds with a pose for at least one antenna
  long long antenna_rounds_without_pose = 0;
  long long reads_unknown_tag = 0;     // reads of EPCs not in the world (ghosts, foreign tags)
  long long reads_excluded = 0;
  std::vector<std::string> antennas;   // antennas whose observations were pooled
  std::string first_pose_error;        // the first tf failure, for the message
};

// One reference tag seen (or not) by one antenna in one round, in the antenna's frame.
struct AntennaObservation {
  Eigen::Vector3d tag_in_antenna = Eigen::Vector3d::Zero();
  bool detected = false;
  double rssi = 0.0;              // dBm of the (first) read if detected
  bool extra_rss_sample = false;  // a further read of an already reported detection: only its RSS counts
  const std::string* epc = nullptr;
  const std::string* antenna = nullptr;
};

// Walks the bag as the learner sees it: every (round, queried antenna with a pose, world tag not excluded).
// Throws std::runtime_error naming the bag/world on unusable input (no inventory, no antenna pose at all, an
// excluded EPC that is not in the world, ...). `options.params` is not used.
AntennaBagLearningReport forEachAntennaObservation(const AntennaBagLearningOptions& options,
                                                   const std::function<void(const AntennaObservation&)>& visit);

// Fills `learner` from the bag (forEachAntennaObservation into AntennaModelLearner::add / addRssSample).
AntennaBagLearningReport learnAntennaModelFromBag(const AntennaBagLearningOptions& options,
                                                  AntennaModelLearner& learner);

struct FingerprintBagLearningOptions {
  std::string bag;
  std::string inventory_topic = "/rfid/inventory";
  std::string pose_topic = "/ground_truth/odom";  // nav_msgs/Odometry; ignored if truth_tum is set
  std::string truth_tum;                          // optional TUM file with the true poses instead
  std::vector<std::string> antennas;              // empty: all
  // Optional: also fed with the truth and the odometry (odom_topic) at every round with both, for the
  // odometry noise of the model file; a bag without odometry adds nothing to it.
  OdometryNoiseLearner* odometry_noise = nullptr;
  std::string odom_topic = "/odom";
};

struct FingerprintBagLearningReport {
  long long inventories = 0;
  long long fingerprints = 0;
  long long without_pose = 0;   // inventories outside the pose trajectory's time span
  long long empty = 0;          // fingerprints without any read (kept: they are k = 0 evidence)
  long long odometry_steps = 0; // rounds given to options.odometry_noise
  std::size_t tags = 0, antennas = 0;
};

FingerprintBagLearningReport learnFingerprintModelFromBag(const FingerprintBagLearningOptions& options,
                                                          FingerprintModelLearner& learner);
// The same, interning EPCs and antenna frames into the given dictionaries: pass the same ones for every
// bag pooled into one learner, or EQU across bags would compare unrelated ids.
FingerprintBagLearningReport learnFingerprintModelFromBag(const FingerprintBagLearningOptions& options,
                                                          FingerprintModelLearner& learner, IdDictionary& tags,
                                                          IdDictionary& antennas);

// All nav_msgs/Odometry poses of `topic` as a trajectory; throws if the topic is empty or unsorted.
std::vector<rfid_core::StampedPose> readOdometryTrajectory(const std::string& bag, const std::string& topic,
                                                std::string* frame_id = nullptr);

// "2026-12-13T08:00:00Z" (UTC, now): the `created` field of model files.
std::string isoTimestampNow();

}  // namespace rfid_sensor_model
