// learn_fingerprint_model: the fingerprint model p(Z = k | d) of Vorst & Zell from a training bag with true
// poses. See README.md ("learn_fingerprint_model") for the options and their defaults.
#include <algorithm>
#include <chrono>
#include <iostream>

#include "rfid_core/CommandLine.h"
#include "rfid_sensor_model/FingerprintModelFile.h"
#include "rfid_sensor_model/ros/BagLearning.h"

using namespace rfid_sensor_model;

int main(int argc, char** argv) {
  rfid_core::CommandLine cl("learn_fingerprint_model",
                 "Compares every pair of training fingerprints (inventories) by EQU and the distance between\n"
                 "their true positions, and writes p(Z = k | d) as a table (KDE + Bayes, Vorst & Zell Sect. V).");
  cl.option("bag", "training bag(s) with /rfid/inventory and a true pose topic; comma-separated bags are pooled", "", true);
  cl.option("out", "fingerprint model file to write (YAML)", "", true);
  cl.option("pose-topic", "nav_msgs/Odometry topic with the true pose", "/ground_truth/odom");
  cl.option("truth", "TUM file(s) with the true poses instead of --pose-topic, one per bag", "");
  cl.option("inventory-topic", "rfid_msgs/Inventory topic", "/rfid/inventory");
  cl.option("antennas", "comma-separated antenna frames to use (default: all)", "");
  cl.option("k-max", "last table row; it pools every k >= k-max", "20");
  cl.option("distance-step", "table resolution (m)", "0.05");
  cl.option("max-distance", "table extent (m); 0 = the largest training pair distance", "0");
  cl.option("histogram-bin", "pair-distance histogram bin before the KDE (m)", "0.005");
  cl.option("bandwidth", "KDE bandwidth (m); 0 = normal reference rule 1.06 sigma n^-1/5 per k", "0");
  cl.option("jaccard-bins", "bins of the Jaccard tables (tag/antenna pairs and tags) written with the EQU table; 0 = none", "20");
  cl.option("odom-topic", "nav_msgs/Odometry topic of the robot's odometry, for the odometry noise; empty = none", "/odom");
  cl.option("motion-horizon", "longest window (rounds) of accumulated heading error the odometry noise fit matches", "64");
  try {
    if (!cl.parse(argc, argv)) {
      std::cout << cl.help();
      return 0;
    }
    FingerprintBagLearningOptions options;
    options.bag = cl.get("bag");
    options.pose_topic = cl.get("pose-topic");
    options.inventory_topic = cl.get("inventory-topic");
    options.antennas = cl.getList("antennas");
    FingerprintModelLearnerParams p;
    p.k_max = static_cast<int>(cl.getInt("k-max", 1, 1000));
    p.distance_step = cl.getDouble("distance-step", 1e-4, 10.0);
    p.max_distance = cl.getDouble("max-distance", 0.0, 1e5);
    p.histogram_bin = cl.getDouble("histogram-bin", 1e-5, 10.0);
    p.bandwidth = cl.getDouble("bandwidth", 0.0, 1e3);
    p.jaccard_bins = static_cast<int>(cl.getInt("jaccard-bins", 0, 1000));
    const int motion_horizon = static_cast<int>(cl.getInt("motion-horizon", 1, 1000000));
    OdometryNoiseLearner noise_learner;
    options.odom_topic = cl.get("odom-topic");
    if (!options.odom_topic.empty()) options.odometry_noise = &noise_learner;
    FingerprintModelLearner learner(p);
    const std::vector<std::string> bags = cl.getList("bag"), truths = cl.getList("truth");
    if (!truths.empty() && truths.size() != bags.size()) {
      throw rfid_core::CommandLineError("learn_fingerprint_model: --truth needs one TUM file per bag");
    }
    FingerprintBagLearningReport report;
    IdDictionary tags, antennas;
    for (std::size_t b = 0; b < bags.size(); ++b) {
      options.bag = bags[b];
      options.truth_tum = truths.empty() ? "" : truths[b];
      const FingerprintBagLearningReport r = learnFingerprintModelFromBag(options, learner, tags, antennas);
      report.inventories += r.inventories;
      report.fingerprints += r.fingerprints;
      report.without_pose += r.without_pose;
      report.empty += r.empty;
      report.odometry_steps += r.odometry_steps;
      report.tags = r.tags;  // the shared dictionaries' sizes so far
      report.antennas = r.antennas;
    }
    FingerprintModelInfo info;
    info.source = cl.get("bag");
    info.created = isoTimestampNow();
    const auto start = std::chrono::steady_clock::now();
    FingerprintModelLearning result = learner.learn(info);
    if (noise_learner.steps() >= 10) result.model.setOdometryNoise(noise_learner.learn(motion_horizon));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    saveFingerprintModel(cl.get("out"), result.model, result.prior);
    std::cout << "learn_fingerprint_model: " << cl.get("out") << ": " << report.fingerprints << " fingerprints ("
              << report.empty << " empty, " << report.without_pose << " inventories without pose), " << report.tags
              << " tags, " << report.antennas << " antennas, " << result.model.info().pairs << " pairs in "
              << seconds << " s; p(Z=0) = " << result.prior[0] << ", mean bandwidth "
              << result.model.info().bandwidth << " m, " << result.model.info().keys_per_round
              << " tag/antenna pairs per round, table " << result.model.kMax() + 1 << " x "
              << result.model.distanceBins() << " to " << result.model.maxDistance() << " m\n";
    const OdometryNoise& noise = result.model.odometryNoise();
    if (noise.known) {
      std::cout << "learn_fingerprint_model: odometry noise from " << noise.steps << " steps (horizon "
                << noise.horizon_steps << "): rot_per_rot " << noise.rot_per_rot << ", rot_per_trans "
                << noise.rot_per_trans << ", trans_per_trans " << noise.trans_per_trans << ", trans_per_rot "
                << noise.trans_per_rot << "\n";
    } else {
      std::cout << "learn_fingerprint_model: no odometry noise (no odometry on '" << options.odom_topic << "')\n";
    }
  } catch (const rfid_core::CommandLineError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "learn_fingerprint_model: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
