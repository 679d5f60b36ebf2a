// Offline twin of the rfid_trajectory_pf node: runs the same TrajectoryEstimator over a bag's /odom and
// /rfid/inventory, in bag order with the messages' header stamps, as fast as the CPU allows, and writes the
// most likely particle's trajectory (TUM). Deterministic for a seed.
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <nav_msgs/Odometry.h>
#include <rfid_msgs/Inventory.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "rfid_sensor_model/FingerprintModelFile.h"
#include "rfid_sensor_model/ros/BagTfBuffer.h"
#include "rfid_sensor_model/ros/InventoryConversion.h"
#include "rfid_core/CommandLine.h"
#include "rfid_core/ProgressBar.h"
#include "rfid_core/TumTrajectory.h"
#include "rfid_trajectory_pf/TrajectoryConfigFile.h"
#include "rfid_trajectory_pf/TrajectoryEstimator.h"
#include "rfid_core/ros/PoseConversion.h"

namespace {

rfid_core::StampedPose toTum(const rfid_trajectory_pf::StampedPose2D& p) {
  rfid_core::StampedPose out;
  out.stamp = p.stamp;
  out.position = {p.pose.x, p.pose.y, 0.0};
  out.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(p.pose.theta, Eigen::Vector3d::UnitZ()));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  // Defaults, then the node's parameter file (--config), then single flags: the node's table throughout.
  rfid_trajectory_pf::TrajectoryConfig config;
  const rfid_core::ParameterTable table = config.table();
  rfid_core::CommandLine cl("estimate_trajectory",
                            "Offline twin of the rfid_trajectory_pf node: runs the same TrajectoryEstimator over a "
                            "bag's odometry and inventories in bag order, as fast as the CPU allows, and writes the "
                            "estimated trajectory (TUM). Deterministic for a seed. Every parameter of the node "
                            "(config/trajectory_pf.yaml) is also a flag; --config reads that file first.");
  cl.option("bag", "input bag", "", true);
  cl.option("out", "estimated trajectory (TUM)", "", true);
  cl.option("config", "the node's parameter file (config/trajectory_pf.yaml); flags override it");
  cl.option("odom-topic", "odometry topic", "/odom");
  cl.option("inventory-topic", "inventory topic", "/rfid/inventory");
  cl.option("odometry-out", "odometry trajectory at the rounds' stamps (TUM)");
  cl.option("estimates-out", "prefix: writes <prefix>.{best,mean,smoothed}.tum");
  cl.option("stats-out", "run statistics (JSON)");
  cl.option("trace-out", "one CSV row per step");
  cl.flag("quiet", "no progress bar");
  table.declareFlags(cl);
  try {
    if (!cl.parse(argc, argv)) {
      std::cout << cl.help();
      return 0;
    }
  } catch (const rfid_core::CommandLineError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  const bool quiet = cl.given("quiet");
  std::map<std::string, std::string> args;  // the file options as given
  for (const char* name : {"bag", "out", "odometry-out", "estimates-out", "stats-out", "trace-out"}) {
    if (cl.given(name)) args[std::string("--") + name] = cl.get(name);
  }
  try {
    if (cl.given("config")) config = rfid_trajectory_pf::loadTrajectoryConfig(cl.get("config"), config);
    table.applyFlags(cl);
    config.validate();
    if (config.model.empty()) throw std::invalid_argument("--model is required (or a `model` key in the --config file)");
    const rfid_trajectory_pf::TrajectoryEstimatorParams& p = config.estimator;
    const rfid_trajectory_pf::TrajectoryFilterParams& f = p.filter;
    const std::string odom_topic = cl.get("odom-topic");
    const std::string inv_topic = cl.get("inventory-topic");
    args["--model"] = config.model;

    auto model = std::make_shared<rfid_sensor_model::FingerprintModel>(
        rfid_sensor_model::loadFingerprintModel(args["--model"]));
    rfid_trajectory_pf::TrajectoryEstimator estimator(model, p);

    // The heading cue needs each antenna's mount: the bag's tf (base frame = the odometry's child frame),
    // looked up once per antenna, as the node does through tf2.
    std::unique_ptr<rfid_sensor_model::BagTfBuffer> tf;
    if (f.heading_cue && f.similarity != rfid_trajectory_pf::Similarity::kTagJaccard) {
      try {
        tf = std::make_unique<rfid_sensor_model::BagTfBuffer>(args["--bag"]);
      } catch (const std::exception& e) {  // a bag without tf: the filter runs without the cue
        std::cerr << "estimate_trajectory: warning: heading_cue: " << e.what()
                  << "; running without the heading cue\n";
      }
    }
    std::string base_frame;
    std::map<std::string, std::string> mount_errors;  // antenna frame → why its tf was not found

    rosbag::Bag bag(args["--bag"], rosbag::bagmode::Read);
    rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{odom_topic, inv_topic}));
    rfid_core::ProgressBar progress("estimate_trajectory", static_cast<long long>(view.size()),
                                            quiet ? nullptr : stderr);
    std::vector<double> correction_ms;  // steps whose fingerprint had similarity candidates
    std::size_t inventories_invalid = 0;  // refused by the conversion, as the node refuses them
    std::size_t messages = 0, odom_messages = 0, rotated_corrections = 0;
    std::unique_ptr<std::ofstream> trace;
    if (args.count("--trace-out")) {
      trace = std::make_unique<std::ofstream>(args["--trace-out"]);
      *trace << "step,stamp,candidates,best_equ,candidate_stamp,n_eff,resampled,best_x,best_y\n";
    }
    const auto consume = [&](const std::vector<rfid_trajectory_pf::StepReport>& reports) {
      for (const auto& r : reports) {
        if (r.corrected) correction_ms.push_back(1e3 * r.correction_seconds);
        if (r.corrected && r.candidates_rotated > 0) ++rotated_corrections;
        if (trace) {
          const auto& f = estimator.filter();
          const auto best = f.particlePose(f.bestParticle());
          *trace << f.stepCount() - reports.size() + (&r - reports.data()) + 1 << "," << std::fixed << r.stamp
                 << "," << r.candidates << "," << r.best_equ << "," << r.best_candidate_stamp << ","
                 << r.effective_sample_size << "," << r.resampled << "," << best.x << "," << best.y << "\n";
        }
      }
    };
    for (const rosbag::MessageInstance& m : view) {
      if (auto odom = m.instantiate<nav_msgs::Odometry>()) {
        ++odom_messages;
        if (base_frame.empty()) base_frame = odom->child_frame_id;
        const auto& pose = odom->pose.pose;
        estimator.addOdometry(odom->header.stamp.toSec(),
                              rfid_core::toPose2(pose));
      } else if (auto inv = m.instantiate<rfid_msgs::Inventory>()) {
        rfid_sensor_model::InventoryRound round;
        if (rfid_sensor_model::toInventoryRound(*inv, round)) {
          if (tf && !base_frame.empty()) {
            for (const auto& antenna : round.antennas) {
              if (estimator.hasAntennaMount(antenna) || mount_errors.count(antenna)) continue;
              Eigen::Isometry3d t;
              std::string error;
              if (tf->lookup(base_frame, antenna, ros::Time(0), t, &error)) {
                estimator.setAntennaMount(antenna, rfid_trajectory_pf::AntennaMount::fromTransform(t));
              } else {
                mount_errors[antenna] = error;
              }
            }
          }
          estimator.addInventory(round);
        } else {
          ++inventories_invalid;
        }
      }
      consume(estimator.process());
      progress.update(static_cast<long long>(++messages));
    }
    consume(estimator.process(true));
    progress.finish();
    if (!estimator.started()) throw std::runtime_error("no odometry on " + odom_topic + " in the bag");

    std::vector<rfid_core::StampedPose> out, odo;
    for (const auto& s : estimator.trajectory()) out.push_back(toTum(s));
    rfid_core::writeTum(args["--out"], out);
    if (args.count("--estimates-out")) {
      for (const auto kind : {rfid_trajectory_pf::TrajectoryEstimate::kBest, rfid_trajectory_pf::TrajectoryEstimate::kMean,
                              rfid_trajectory_pf::TrajectoryEstimate::kSmoothed}) {
        std::vector<rfid_core::StampedPose> poses;
        for (const auto& s : estimator.trajectory(kind)) poses.push_back(toTum(s));
        rfid_core::writeTum(args["--estimates-out"] + "." + rfid_trajectory_pf::trajectoryEstimateName(kind) + ".tum",
                                    poses);
      }
    }
    if (args.count("--odometry-out")) {
      for (const auto& s : estimator.odometryTrajectory()) odo.push_back(toTum(s));
      rfid_core::writeTum(args["--odometry-out"], odo);
    }

    const auto c = estimator.counters();
    const auto& oc = estimator.odometry().counters();
    const auto& tree = estimator.filter().tree();
    double last100 = 0.0;
    const std::size_t tail = std::min<std::size_t>(100, correction_ms.size());
    for (std::size_t i = correction_ms.size() - tail; i < correction_ms.size(); ++i) last100 += correction_ms[i];
    if (tail > 0) last100 /= tail;
    const auto density = estimator.fingerprintDensity();
    for (const auto& [antenna, error] : mount_errors)
      std::cerr << "estimate_trajectory: warning: heading_cue: no tf " << base_frame << " -> " << antenna
                << " in the bag (" << error << "); that antenna's reads take no part in the heading cue\n";
    // Not silenced by --quiet: the estimate is likely biased, whoever reads the output should know.
    if (density.mismatch) {
      std::cerr << "estimate_trajectory: warning: tag density unlike the model's training data: " << density.describe()
                << " (factor " << density.factor << " > --density-tolerance " << p.density_tolerance
                << "); the model maps absolute tag counts to distances, so loop closures will be biased\n";
    }
    std::ostringstream json;
    const auto& motion = estimator.motionParams();
    json << "{\"similarity\": \"" << rfid_trajectory_pf::similarityName(f.similarity) << "\", \"estimate\": \""
         << rfid_trajectory_pf::trajectoryEstimateName(p.estimate) << "\", \"min_ess_ratio\": " << f.min_ess_ratio << ", \"min_evidence_ratio\": " << f.min_evidence_ratio
         << ", \"motion\": [" << motion.rot_per_rot << ", " << motion.rot_per_trans << ", " << motion.trans_per_trans
         << ", " << motion.trans_per_rot << "], \"particles\": " << f.particles << ", \"e_min\": " << f.e_min << ", \"s_max\": " << f.s_max
         << ", \"seed\": " << f.seed << ", \"rot_noise_scale\": " << p.rot_noise_scale
         << ", \"heading_cue\": " << (f.heading_cue ? "true" : "false")
         << ", \"heading_cue_turns\": " << estimator.filter().headingCueTurns().size()
         << ", \"rotated_corrections\": " << rotated_corrections
         << ", \"steps\": " << c.steps << ", \"corrections\": " << c.corrections
         << ", \"resamplings\": " << c.resamplings << ", \"fingerprints\": " << estimator.filter().index().size()
         << ", \"mean_last100_correction_ms\": " << last100 << ", \"live_nodes\": " << tree.liveNodes()
         << ", \"pool_nodes\": " << tree.poolSize() << ", \"inventories\": " << c.inventories
         << ", \"inventories_invalid\": " << inventories_invalid
         << ", \"inventories_out_of_order\": " << c.inventories_out_of_order
         << ", \"inventories_empty\": " << c.inventories_empty
         << ", \"inventories_no_odometry\": " << c.inventories_no_odometry
         << ", \"inventories_stale_odometry\": " << c.inventories_stale_odometry
         << ", \"reads_unknown_antenna\": " << c.reads_unknown_antenna << ", \"odometry_messages\": " << odom_messages
         << ", \"odometry_out_of_order\": " << oc.out_of_order << ", \"odometry_jumps\": " << oc.jumps
         << ", \"odometry_gaps\": " << oc.gaps << ", \"odometry_non_finite\": " << oc.non_finite
         << ", \"inventories_queue_overflow\": " << c.inventories_queue_overflow
         << ", \"keys_per_round\": " << density.keys_per_round
         << ", \"model_keys_per_round\": " << density.model_keys_per_round
         << ", \"density_mismatch\": " << (density.mismatch ? "true" : "false") << "}";
    if (args.count("--stats-out")) {
      std::ofstream s(args["--stats-out"]);
      s << json.str() << "\n";
      if (!s) throw std::runtime_error("cannot write " + args["--stats-out"]);
    }
    if (!quiet) std::cerr << json.str() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "estimate_trajectory: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
