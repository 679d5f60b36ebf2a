// Offline twin of the rfid_floor_localizer node: the same core (FloorPipeline) on a bag, with the bag's
// header stamps, as fast as the CPU allows, deterministic for a fixed seed. The bag's messages go in in
// their recorded order, the order rosbag play publishes them in, and the pipeline puts them into stamp
// order exactly as it does in the node. Writes <prefix>.<estimator>.tum per estimator.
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
#include "rfid_floor_localizer/FloorPipeline.h"
#include "rfid_core/CommandLine.h"
#include "rfid_core/ProgressBar.h"
#include "rfid_core/TumTrajectory.h"
#include "rfid_sensor_model/ros/BagTfBuffer.h"
#include "rfid_sensor_model/ros/InventoryConversion.h"
#include "rfid_core/ros/PoseConversion.h"

using namespace rfid_floor_localizer;

int main(int argc, char** argv) {
  rfid_core::CommandLine cl(
      "localize_floor",
      "MCPF, QEKF and QEFIR on a bag (offline twin of the rfid_floor_localizer node); writes\n"
      "<prefix>.<estimator>.tum, one pose per odometry step after the global localization.");
  cl.option("bag", "input bag (odometry, floor reads, coupling error, tf)", "", true);
  cl.option("out", "output prefix", "", true);
  cl.option("config", "the node's parameter file (config/floor_localizer.yaml); flags override it");
  cl.option("odom-topic", "odometry topic", "/odom");
  cl.option("reads-topic", "floor reads topic", "/rfid/floor_reads");
  cl.option("coupling-topic", "Mecanum coupling error topic", "/odom_coupling_error");
  cl.flag("quiet", "no progress bar and no summary");
  // Defaults, then the node's parameter file (--config), then single flags: the node's table throughout.
  FloorLocalizerConfig config;
  const rfid_core::ParameterTable table = config.table();
  table.declareFlags(cl);
  std::string bag_path, out_prefix, odom_topic, reads_topic, coupling_topic;
  bool quiet = false;
  try {
    if (!cl.parse(argc, argv)) {
      std::cout << cl.help();
      return 0;
    }
    bag_path = cl.get("bag");
    out_prefix = cl.get("out");
    odom_topic = cl.get("odom-topic");
    reads_topic = cl.get("reads-topic");
    coupling_topic = cl.get("coupling-topic");
    quiet = cl.given("quiet");
    if (cl.given("config")) config = loadFloorLocalizerConfig(cl.get("config"), config);
    table.applyFlags(cl);
    // Running a subset without its primary (--estimators qefir): the first one runs tf, as the node would be told.
    const auto& e = config.localizer.estimators;
    if (!cl.given("primary") && !e.empty() && std::find(e.begin(), e.end(), config.primary) == e.end()) {
      config.primary = e.front();
    }
    if (config.floor_map.empty()) throw std::invalid_argument("localize_floor: --floor-map (or floor_map in --config) is required");
    config.validate();
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n" << cl.help();
    return 2;
  }

  try {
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

    FloorPipeline pipeline(map, config.detectionArea(), config.localizer, config.pipeline);
    std::vector<std::vector<rfid_core::StampedPose>> out(pipeline.localizer().estimators().size());
    pipeline.onStep([&](double stamp, bool) {
      const auto& estimators = pipeline.localizer().estimators();
      for (std::size_t k = 0; k < out.size(); ++k) {
        const PoseVector x = estimators[k]->pose();
        rfid_core::StampedPose s;
        s.stamp = stamp;
        s.position = Eigen::Vector3d(x.x(), x.y(), 0.0);
        s.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(x.z(), Eigen::Vector3d::UnitZ()));
        out[k].push_back(s);
      }
    });
    pipeline.onReset([&](double from, double to) {
      if (!quiet) std::fprintf(stderr, "localize_floor: time jumps back from %.3f to %.3f s: estimators reset\n", from, to);
    });

    rosbag::Bag bag(bag_path, rosbag::bagmode::Read);
    std::vector<std::string> topics = {odom_topic, reads_topic};
    if (config.use_coupling_error) topics.push_back(coupling_topic);
    rosbag::View view(bag, rosbag::TopicQuery(topics));
    rfid_core::ProgressBar progress("localize_floor", static_cast<long long>(view.size()));
    const auto start = std::chrono::steady_clock::now();
    long long i = 0;
    for (const rosbag::MessageInstance& m : view) {
      if (m.getTopic() == odom_topic) {
        if (auto o = m.instantiate<nav_msgs::Odometry>()) {
          const auto& p = o->pose.pose;
          pipeline.addOdometry(o->header.stamp.toSec(), PoseVector(p.position.x, p.position.y, rfid_core::yawOf(p.orientation)));
        }
      } else if (m.getTopic() == reads_topic) {
        if (auto inv = m.instantiate<rfid_msgs::Inventory>()) {
          rfid_sensor_model::InventoryRound round;
          std::string error;
          if (!rfid_sensor_model::toInventoryRound(*inv, round, &error)) {
            pipeline.drop("malformed", error);
            continue;
          }
          std::vector<std::string> uids;
          for (const auto& r : round.reads) uids.push_back(r.epc);
          pipeline.addRead(round.stamp, uids);
        }
      } else if (auto c = m.instantiate<geometry_msgs::Vector3Stamped>()) {
        pipeline.addCouplingError(c->header.stamp.toSec(), c->vector.x);
      }
      if (!quiet && (++i & 1023) == 0) progress.update(i);
    }
    pipeline.flush();
    progress.finish();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const auto& estimators = pipeline.localizer().estimators();
    for (std::size_t k = 0; k < out.size(); ++k) {
      rfid_core::writeTum(out_prefix + "." + estimators[k]->name() + ".tum", out[k]);
    }
    if (!quiet) {
      const FloorLocalizerCounters& c = pipeline.localizer().counters();
      std::printf("localize_floor: %zu odometry, %zu polls (%zu with a known tag), %zu steps in %.2f s\n",
                  c.odometry_messages, c.reads, c.tag_reads, c.steps, seconds);
      std::printf("  dropped: %s; time jumps %llu\n", pipeline.drops().summary().c_str(),
                  static_cast<unsigned long long>(pipeline.timeJumps()));
      const FloorLocalizer& loc = pipeline.localizer();
      if (loc.localized()) {
        const PoseVector g = loc.globalLocalization().pose();
        std::printf("  global localization at (%.3f, %.3f, %.1f deg), baseline %.3f m\n", g.x(), g.y(),
                    g.z() * 180.0 / M_PI, loc.globalLocalization().baseline());
      } else {
        std::printf("  never localized (fewer than two distinct tags detected): empty trajectories\n");
      }
      for (std::size_t k = 0; k < out.size(); ++k) {
        std::printf("  wrote %s.%s.tum (%zu poses)\n", out_prefix.c_str(), estimators[k]->name(), out[k].size());
      }
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "localize_floor: " << e.what() << "\n";
    return 1;
  }
}
