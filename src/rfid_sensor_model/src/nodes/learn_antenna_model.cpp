// learn_antenna_model: the 3D (or 2D) antenna model of Liu, Koch & Zell from a training bag and the world's
// reference tags. See README.md ("learn_antenna_model") for the options and their defaults.
#include <cmath>
#include <iostream>
#include <set>

#include "rfid_sensor_model/AntennaModelFile.h"
#include "rfid_core/CommandLine.h"
#include "rfid_sensor_model/ros/BagLearning.h"

using namespace rfid_sensor_model;

int main(int argc, char** argv) {
  rfid_core::CommandLine cl("learn_antenna_model",
                 "Counts detections and non-detections of the world's reference tags per grid cell of each\n"
                 "antenna's frame (and the RSS per cell) over all inventories of a bag; writes the model file.");
  cl.option("bag", "training bag(s) with /rfid/inventory, /tf, /tf_static; comma-separated bags are pooled", "", true);
  cl.option("world", "world file with the reference tags (frame, tags: [{epc, position}])", "", true);
  cl.option("out", "antenna model file to write (YAML)", "", true);
  cl.option("dims", "2 or 3", "3");
  cl.option("type", "detection or combined (detection rate times Gaussian RSS density)", "combined");
  cl.option("exclude", "comma-separated EPCs to leave out of learning", "");
  cl.option("antennas", "comma-separated antenna frames to pool (default: all queried)", "");
  cl.option("cell-size", "grid cell edge (m)", "0.25");
  // 8 m on every side: the readers of the calibrated presets read to about 8 m, and not only in front: diffuse
  // multipath brings 39 % of the real L-CAS reads (24 % of the calibrated simulator's) from behind the antenna
  // (rfid_sim_reader README, calibration table). A grid that stops 2 m behind the antenna (-2,8,-4,4 before) puts
  // those reads outside, at the floor: every particle "contradicts" them, clouds are re-initialised and tags
  // are flagged moved that never moved.
  cl.option("extent", "grid extent xmin,xmax,ymin,ymax,zmin,zmax in the antenna frame (m)", "-8,8,-8,8,-2.5,2.5");
  cl.option("pose-topic", "nav_msgs/Odometry topic with the base pose in the world frame (default: tf "
            "world frame -> antenna, the robot's own localization)", "");
  cl.option("inventory-topic", "rfid_msgs/Inventory topic", "/rfid/inventory");
  cl.option("prior-strength", "pseudo-observations of the neighbourhood Beta prior per cell", "50");
  cl.option("rss-prior-strength", "pseudo-detections of the neighbourhood RSS prior per cell", "30");
  cl.option("min-rss-std", "lower bound of the per-cell RSS standard deviation (dB)", "1");
  cl.option("floor", "floor probability of the lookups", "0.001");
  try {
    if (!cl.parse(argc, argv)) {
      std::cout << cl.help();
      return 0;
    }
    const long long dims = cl.getInt("dims", 2, 3);
    const std::string type = cl.get("type");
    if (type != "detection" && type != "combined") {
      throw rfid_core::CommandLineError("learn_antenna_model: --type must be detection or combined, got '" + type + "'");
    }
    AntennaBagLearningOptions options;
    options.bag = cl.get("bag");
    options.world = cl.get("world");
    options.pose_topic = cl.get("pose-topic");
    options.inventory_topic = cl.get("inventory-topic");
    options.exclude = cl.getList("exclude");
    options.antennas = cl.getList("antennas");
    AntennaModelLearnerParams& p = options.params;
    p = dims == 2 ? AntennaModelLearnerParams::defaults2D() : AntennaModelLearnerParams{};
    p.type = type == "combined" ? ModelType::kCombined : ModelType::kDetection;
    const double cell = cl.getDouble("cell-size", 0.01, 10.0);
    const std::vector<double> e = cl.getDoubles("extent", 6);
    for (int a = 0; a < 3; ++a) {
      const double lo = e[2 * a], hi = e[2 * a + 1];
      if (!(hi > lo)) throw rfid_core::CommandLineError("learn_antenna_model: --extent: max must exceed min on every axis");
      if (dims == 2 && a == 2) continue;
      const int n = static_cast<int>(std::ceil((hi - lo) / cell - 1e-9));
      p.grid.min_corner[a] = lo;
      p.grid.cell_size[a] = cell;
      p.grid.cells[a] = n;
    }
    p.prior_strength = cl.getDouble("prior-strength", 0.0, 1e6);
    p.rss_prior_strength = cl.getDouble("rss-prior-strength", 0.0, 1e6);
    p.min_rss_std = cl.getDouble("min-rss-std", 1e-3, 100.0);
    p.floor_probability = cl.getDouble("floor", 1e-12, 0.49);

    AntennaModelLearner learner(p);
    AntennaBagLearningReport report;
    std::set<std::string> antennas;
    for (const std::string& bag : cl.getList("bag")) {
      options.bag = bag;
      const AntennaBagLearningReport r = learnAntennaModelFromBag(options, learner);
      report.inventories += r.inventories;
      report.rounds_used += r.rounds_used;
      report.antenna_rounds_without_pose += r.antenna_rounds_without_pose;
      report.reads_unknown_tag += r.reads_unknown_tag;
      antennas.insert(r.antennas.begin(), r.antennas.end());
    }
    AntennaModelInfo info;
    info.source = cl.get("bag");
    info.created = isoTimestampNow();
    for (const auto& a : antennas) info.antennas += (info.antennas.empty() ? "" : ",") + a;
    if (!options.exclude.empty()) {
      std::string ex;
      for (const auto& x : options.exclude) ex += (ex.empty() ? "" : ",") + x;
      info.source += " (excluded: " + ex + ")";
    }
    const AntennaModel model = learner.learn(info);
    saveAntennaModel(cl.get("out"), model, learner.counts());
    std::cout << "learn_antenna_model: " << cl.get("out") << ": " << dims << "D " << type << " model, "
              << model.grid().cells.x() << "x" << model.grid().cells.y() << "x" << model.grid().cells.z()
              << " cells, " << learner.observations() << " observations (" << learner.detections()
              << " detections, " << learner.outsideGrid() << " outside the grid) from " << report.rounds_used << "/"
              << report.inventories << " inventories, antennas " << info.antennas << ", max range "
              << model.maxRange() << " m";
    if (report.antenna_rounds_without_pose > 0) {
      std::cout << "; " << report.antenna_rounds_without_pose << " antenna rounds without pose";
    }
    if (report.reads_unknown_tag > 0) std::cout << "; " << report.reads_unknown_tag << " reads of unknown tags";
    std::cout << "\n";
  } catch (const rfid_core::CommandLineError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "learn_antenna_model: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
