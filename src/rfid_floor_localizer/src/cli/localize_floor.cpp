// Offline twin of the rfid_floor_localizer node: the same core (FloorPipeline) on a bag, with the bag's
// header stamps, as fast as the CPU allows, deterministic for a fixed seed. The bag's messages go in in
// their recorded order, the order rosbag play publishes them in, and the pipeline puts them into stamp
// order exactly as it does in the node. Writes <prefix>.<estimator>.tum per estimator.
#include <tf2/utils.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "rfid_floor_localizer/FloorLocalizerConfig.h"
#include "rfid_floor_localizer/FloorPipeline.h"
#include "FloorBagInputs.h"
#include "rfid_core/CommandLine.h"
#include "rfid_core/ProgressBar.h"
#include "rfid_core/TumTrajectory.h"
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
  cl.option("calibration", "parameter file from calibrate_floor, loaded after --config (flags still override it)");
  declareTopicOptions(cl, true);
  cl.flag("quiet", "no progress bar and no summary");
  // Defaults, then the node's parameter file (--config), then a calibration drive's (--calibration), then single flags: the node's table throughout.
  FloorLocalizerConfig config;
  const rfid_core::ParameterTable table = config.table();
  table.declareFlags(cl);
  std::string bag_path, out_prefix;
  FloorBagTopics topics;
  bool quiet = false;
  try {
    if (!cl.parse(argc, argv)) {
      std::cout << cl.help();
      return 0;
    }
    bag_path = cl.get("bag");
    out_prefix = cl.get("out");
    topics = topicsFrom(cl, true);
    quiet = cl.given("quiet");
    if (cl.given("config")) config = loadFloorLocalizerConfig(cl.get("config"), config);
    if (cl.given("calibration")) config = loadFloorLocalizerConfig(cl.get("calibration"), config);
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

    // Antenna pose on the robot from the bag's tf; centred if the bag has none.
    std::string why;
    if (!antennaOffsetFromBag(bag_path, config.base_frame, config.antenna_frame, config.localizer.measurement.antenna_offset, &why) &&
        !quiet) {
      std::cerr << "localize_floor: " << why << ": antenna assumed at the robot centre\n";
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

    if (!config.use_coupling_error) topics.coupling.clear();
    std::unique_ptr<rfid_core::ProgressBar> progress;  // made on the first update, when the total is known
    const auto start = std::chrono::steady_clock::now();
    FloorBagHandlers on;
    on.odometry = [&](double stamp, const PoseVector& pose) { pipeline.addOdometry(stamp, pose); };
    on.poll = [&](double stamp, const std::vector<std::string>& uids) { pipeline.addRead(stamp, uids); };
    on.coupling = [&](double stamp, double phi_e) { pipeline.addCouplingError(stamp, phi_e); };
    on.malformed = [&](const std::string& error) { pipeline.drop("malformed", error); };
    if (!quiet) {
      on.progress = [&](long long done, long long total) {
        if (!progress) progress = std::make_unique<rfid_core::ProgressBar>("localize_floor", total);
        progress->update(done);
      };
    }
    readFloorBag(bag_path, topics, on);
    pipeline.flush();
    if (progress) progress->finish();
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
