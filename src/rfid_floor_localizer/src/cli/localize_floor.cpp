// Offline twin of the rfid_floor_localizer node: the same core on a bag, with the bag's header stamps, as
// fast as the CPU allows, deterministic for a fixed seed. Writes <prefix>.<estimator>.tum per estimator.
#include <geometry_msgs/Vector3Stamped.h>
#include <nav_msgs/Odometry.h>
#include <rfid_msgs/Inventory.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <tf2/utils.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "rfid_floor_localizer/FloorLocalizerConfig.h"
#include "rfid_sensor_model/ProgressBar.h"
#include "rfid_sensor_model/TumTrajectory.h"
#include "rfid_sensor_model/ros/BagTfBuffer.h"
#include "rfid_sensor_model/ros/InventoryConversion.h"

using namespace rfid_floor_localizer;

namespace {

const char* kUsage =
    "usage: localize_floor --bag <run.bag> --floor <floor.yaml> --out <prefix>\n"
    "         [--config <floor_localizer.yaml>] [--estimators mcpf,qekf,qefir] [--seed n]\n"
    "         [--horizon N] [--particles n] [--odom-topic /odom] [--reads-topic /rfid/floor_reads]\n"
    "         [--coupling-topic /odom_coupling_error] [--no-coupling] [--quiet]\n"
    "Writes <prefix>.<estimator>.tum (one pose per odometry step after the global localization).\n";

// One input event; sorting by (stamp, kind) feeds coupling, then reads, then odometry of the same stamp,
// so that a poll is attached to the odometry step it ended in whatever order the bag recorded them.
struct Event {
  double stamp;
  int kind;  // 0 coupling, 1 read, 2 odometry
  Pose2 pose;
  double value;
  std::vector<std::string> uids;
};

}  // namespace

int main(int argc, char** argv) {
  std::string bag_path, floor_path, out_prefix, config_path, estimators, odom_topic = "/odom",
      reads_topic = "/rfid/floor_reads", coupling_topic = "/odom_coupling_error";
  long long seed = -1, horizon = -1, particles = -1;
  bool quiet = false, no_coupling = false;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto next = [&]() -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
        return argv[++i];
      };
      if (a == "--bag") bag_path = next();
      else if (a == "--floor") floor_path = next();
      else if (a == "--out") out_prefix = next();
      else if (a == "--config") config_path = next();
      else if (a == "--estimators") estimators = next();
      else if (a == "--seed") seed = std::stoll(next());
      else if (a == "--horizon") horizon = std::stoll(next());
      else if (a == "--particles") particles = std::stoll(next());
      else if (a == "--odom-topic") odom_topic = next();
      else if (a == "--reads-topic") reads_topic = next();
      else if (a == "--coupling-topic") coupling_topic = next();
      else if (a == "--no-coupling") no_coupling = true;
      else if (a == "--quiet") quiet = true;
      else if (a == "-h" || a == "--help") { std::cout << kUsage; return 0; }
      else throw std::invalid_argument("unknown argument " + a);
    }
    if (bag_path.empty() || out_prefix.empty()) throw std::invalid_argument("--bag and --out are required");
  } catch (const std::exception& e) {
    std::cerr << "localize_floor: " << e.what() << "\n" << kUsage;
    return 2;
  }

  try {
    FloorLocalizerConfig config;
    if (!config_path.empty()) config = loadFloorLocalizerConfig(config_path);
    if (!estimators.empty()) {
      config.localizer.estimators = splitEstimatorList(estimators);
      if (std::find(config.localizer.estimators.begin(), config.localizer.estimators.end(), config.primary) ==
          config.localizer.estimators.end()) {
        config.primary = config.localizer.estimators.front();
      }
    }
    if (seed >= 0) config.localizer.mcpf.seed = static_cast<std::uint64_t>(seed);
    if (horizon >= 0) config.localizer.qefir.horizon = static_cast<int>(horizon);
    if (particles >= 0) config.localizer.mcpf.particles = static_cast<int>(particles);
    if (no_coupling) config.use_coupling_error = false;
    if (!floor_path.empty()) config.floor_map = floor_path;
    if (config.floor_map.empty()) throw std::invalid_argument("--floor (or floor_map in --config) is required");
    config.validate();
    const FloorMap map = FloorMap::loadYaml(config.floor_map);

    // Antenna pose on the robot from the bag's tf (never hard-coded); centred if the bag has none.
    try {
      const rfid_sensor_model::BagTfBuffer tf(bag_path);
      Eigen::Isometry3d t;
      std::string error;
      if (tf.lookup(config.base_frame, config.antenna_frame, ros::Time(0), t, &error)) {
        config.localizer.measurement.antenna_offset = FloorMeasurementModel::antennaOffsetOnFloor(t);
      } else if (!quiet) {
        std::cerr << "localize_floor: no tf " << config.base_frame << " -> " << config.antenna_frame
                  << " in the bag (" << error << "): antenna assumed at the robot centre\n";
      }
    } catch (const std::exception& e) {
      if (!quiet) std::cerr << "localize_floor: " << e.what() << ": antenna assumed at the robot centre\n";
    }

    std::vector<Event> events;
    std::size_t bad_inventories = 0;
    {
      rosbag::Bag bag(bag_path, rosbag::bagmode::Read);
      std::vector<std::string> topics = {odom_topic, reads_topic};
      if (config.use_coupling_error) topics.push_back(coupling_topic);
      rosbag::View view(bag, rosbag::TopicQuery(topics));
      for (const rosbag::MessageInstance& m : view) {
        if (m.getTopic() == odom_topic) {
          if (auto o = m.instantiate<nav_msgs::Odometry>()) {
            const auto& p = o->pose.pose;
            events.push_back({o->header.stamp.toSec(), 2,
                              Pose2(p.position.x, p.position.y, tf2::getYaw(p.orientation)), 0.0, {}});
          }
        } else if (m.getTopic() == reads_topic) {
          if (auto inv = m.instantiate<rfid_msgs::Inventory>()) {
            rfid_sensor_model::InventoryRound round;
            if (!rfid_sensor_model::toInventoryRound(*inv, round)) {
              ++bad_inventories;
              continue;
            }
            Event e{round.stamp, 1, Pose2::Zero(), 0.0, {}};
            for (const auto& r : round.reads) e.uids.push_back(r.epc);
            events.push_back(std::move(e));
          }
        } else if (auto c = m.instantiate<geometry_msgs::Vector3Stamped>()) {
          events.push_back({c->header.stamp.toSec(), 0, Pose2::Zero(), c->vector.x, {}});
        }
      }
    }
    std::stable_sort(events.begin(), events.end(), [](const Event& a, const Event& b) {
      return a.stamp != b.stamp ? a.stamp < b.stamp : a.kind < b.kind;
    });

    FloorLocalizer localizer(map, config.detectionArea(), config.localizer);
    std::vector<std::vector<rfid_sensor_model::StampedPose>> out(localizer.estimators().size());
    rfid_sensor_model::ProgressBar progress("localize_floor", static_cast<long long>(events.size()));
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < events.size(); ++i) {
      const Event& e = events[i];
      if (e.kind == 0) localizer.addCouplingError(e.stamp, e.value);
      if (e.kind == 1) localizer.addRead(e.stamp, e.uids);
      if (e.kind == 2 && localizer.addOdometry(e.stamp, e.pose) && localizer.localized()) {
        for (std::size_t k = 0; k < out.size(); ++k) {
          const Pose2 x = localizer.estimators()[k]->pose();
          rfid_sensor_model::StampedPose s;
          s.stamp = e.stamp;
          s.position = Eigen::Vector3d(x.x(), x.y(), 0.0);
          s.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(x.z(), Eigen::Vector3d::UnitZ()));
          out[k].push_back(s);
        }
      }
      if (!quiet && (i & 1023) == 0) progress.update(static_cast<long long>(i));
    }
    progress.finish();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (std::size_t k = 0; k < out.size(); ++k) {
      rfid_sensor_model::writeTum(out_prefix + "." + localizer.estimators()[k]->name() + ".tum", out[k]);
    }
    const FloorLocalizerCounters& c = localizer.counters();
    if (!quiet) {
      std::printf("localize_floor: %zu odometry, %zu polls (%zu with a known tag), %zu steps in %.2f s\n",
                  c.odometry_messages, c.reads, c.tag_reads, c.steps, seconds);
      std::printf("  unknown UIDs %zu, multi-tag reads %zu, odometry jumps %zu, out of order %zu, "
                  "reads before localization %zu, malformed inventories %zu\n",
                  c.unknown_uids, c.multi_tag_reads, c.odometry_jumps, c.odometry_out_of_order,
                  c.reads_before_localization, bad_inventories);
      if (localizer.localized()) {
        const Pose2 g = localizer.globalLocalization().pose();
        std::printf("  global localization at (%.3f, %.3f, %.1f deg), baseline %.3f m\n", g.x(), g.y(),
                    g.z() * 180.0 / M_PI, localizer.globalLocalization().baseline());
      } else {
        std::printf("  never localized (fewer than two distinct tags detected): empty trajectories\n");
      }
      for (std::size_t k = 0; k < out.size(); ++k) {
        std::printf("  wrote %s.%s.tum (%zu poses)\n", out_prefix.c_str(), localizer.estimators()[k]->name(), out[k].size());
      }
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "localize_floor: " << e.what() << "\n";
    return 1;
  }
}
