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
#include "rfid_sensor_model/ProgressBar.h"
#include "rfid_sensor_model/TumTrajectory.h"
#include "rfid_trajectory_pf/TrajectoryConfigFile.h"
#include "rfid_trajectory_pf/TrajectoryEstimator.h"
#include "rfid_trajectory_pf/ros/InventoryIntake.h"

namespace {

const char* kUsage =
    "usage: estimate_trajectory --bag <run.bag> --model <fingerprint_model.yaml> --out <traj.tum>\n"
    "         [--config <trajectory_pf.yaml>]  (the node's parameter file; the options below override it)\n"
    "         [--particles N=1000] [--e-min k=5] [--s-max s=1] [--seed n=1] [--rot-noise-scale λ=0]\n"
    "         [--candidate-min-age s=10] [--oblivion-age s=0] [--resample-threshold f=0.05]\n"
    "         [--candidate-axis-tolerance rad=pi/2 (every candidate)]\n"
    "         [--rot-per-rot a=0.05] [--rot-per-trans a=0.02] [--trans-per-trans a=0.02]\n"
    "         [--odometry-wait s=2] [--density-tolerance factor=1.5 (0 = off)]\n"
    "         [--similarity equ|jaccard|tag_jaccard] [--min-ess-ratio r] [--min-evidence-ratio r]\n"
    "         [--estimate best|mean|smoothed]\n"
    "         [--motion-from-model 0|1] [--estimates-out <prefix> (writes <prefix>.{best,mean,smoothed}.tum)]\n"
    "         [--odom-topic /odom] [--inventory-topic /rfid/inventory]\n"
    "         [--odometry-out <odom.tum>] [--stats-out <stats.json>] [--trace-out <steps.csv>] [--quiet]\n";

double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

rfid_sensor_model::StampedPose toTum(const rfid_trajectory_pf::StampedPose2D& p) {
  rfid_sensor_model::StampedPose out;
  out.stamp = p.stamp;
  out.position = {p.pose.x, p.pose.y, 0.0};
  out.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(p.pose.theta, Eigen::Vector3d::UnitZ()));
  return out;
}

double number(const std::map<std::string, std::string>& args, const std::string& key, double fallback) {
  const auto it = args.find(key);
  if (it == args.end()) return fallback;
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(it->second, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != it->second.size()) throw std::invalid_argument(key + ": not a number: '" + it->second + "'");
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  std::map<std::string, std::string> args;
  bool quiet = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    }
    if (a == "--quiet") {
      quiet = true;
      continue;
    }
    if (a.rfind("--", 0) != 0 || i + 1 >= argc) {
      std::cerr << "estimate_trajectory: bad argument '" << a << "'\n" << kUsage;
      return 2;
    }
    args[a] = argv[++i];
  }
  static const char* known[] = {"--bag", "--config", "--model", "--odometry-wait", "--density-tolerance", "--candidate-axis-tolerance", "--out", "--particles", "--e-min", "--s-max", "--seed",
                                "--rot-noise-scale", "--candidate-min-age", "--oblivion-age",
                                "--resample-threshold", "--rot-per-rot", "--rot-per-trans",
                                "--trans-per-trans", "--odom-topic", "--inventory-topic", "--odometry-out",
                                "--stats-out", "--trace-out", "--similarity", "--min-ess-ratio", "--min-evidence-ratio", "--estimate",
                                "--motion-from-model", "--estimates-out"};
  for (const auto& [k, v] : args) {
    bool ok = false;
    for (const char* n : known) ok |= k == n;
    if (!ok) {
      std::cerr << "estimate_trajectory: unknown option " << k << "\n" << kUsage;
      return 2;
    }
  }
  if (!args.count("--bag") || !args.count("--out")) {
    std::cerr << kUsage;
    return 2;
  }
  try {
    rfid_trajectory_pf::TrajectoryEstimatorParams p;
    if (args.count("--config")) {
      const auto config = rfid_trajectory_pf::loadTrajectoryConfig(args["--config"]);
      p = config.estimator;
      if (!args.count("--model") && !config.model.empty()) args["--model"] = config.model;
    }
    if (!args.count("--model"))
      throw std::invalid_argument("--model is required (or a `model` key in the --config file)");
    auto& f = p.filter;
    const double particles = number(args, "--particles", f.particles);
    const double e_min = number(args, "--e-min", f.e_min);
    const double s_max = number(args, "--s-max", f.s_max);
    const double seed = number(args, "--seed", double(f.seed));
    if (particles != std::floor(particles) || e_min != std::floor(e_min) || s_max != std::floor(s_max) ||
        seed != std::floor(seed) || seed < 0)
      throw std::invalid_argument("--particles, --e-min, --s-max and --seed take non-negative integers");
    f.particles = static_cast<int>(particles);
    f.e_min = static_cast<int>(e_min);
    f.s_max = static_cast<int>(s_max);
    f.seed = static_cast<std::uint64_t>(seed);
    f.candidate_min_age = number(args, "--candidate-min-age", f.candidate_min_age);
    f.oblivion_age = number(args, "--oblivion-age", f.oblivion_age);
    f.candidate_axis_tolerance = number(args, "--candidate-axis-tolerance", f.candidate_axis_tolerance);
    f.resample_threshold = number(args, "--resample-threshold", f.resample_threshold);
    f.motion.rot_per_rot = number(args, "--rot-per-rot", f.motion.rot_per_rot);
    f.motion.rot_per_trans = number(args, "--rot-per-trans", f.motion.rot_per_trans);
    f.motion.trans_per_trans = number(args, "--trans-per-trans", f.motion.trans_per_trans);
    p.rot_noise_scale = number(args, "--rot-noise-scale", p.rot_noise_scale);
    p.odometry_wait = number(args, "--odometry-wait", p.odometry_wait);
    p.density_tolerance = number(args, "--density-tolerance", p.density_tolerance);
    f.min_ess_ratio = number(args, "--min-ess-ratio", f.min_ess_ratio);
    f.min_evidence_ratio = number(args, "--min-evidence-ratio", f.min_evidence_ratio);
    if (args.count("--similarity")) f.similarity = rfid_trajectory_pf::parseSimilarity(args["--similarity"]);
    if (args.count("--estimate")) p.estimate = rfid_trajectory_pf::parseTrajectoryEstimate(args["--estimate"]);
    if (args.count("--motion-from-model")) {
      const double v = number(args, "--motion-from-model", 1.0);
      if (v != 0.0 && v != 1.0) throw std::invalid_argument("--motion-from-model takes 0 or 1");
      p.motion_from_model = v == 1.0;
    }
    const std::string odom_topic = args.count("--odom-topic") ? args["--odom-topic"] : "/odom";
    const std::string inv_topic = args.count("--inventory-topic") ? args["--inventory-topic"] : "/rfid/inventory";

    auto model = std::make_shared<rfid_sensor_model::FingerprintModel>(
        rfid_sensor_model::loadFingerprintModel(args["--model"]));
    rfid_trajectory_pf::TrajectoryEstimator estimator(model, p);

    rosbag::Bag bag(args["--bag"], rosbag::bagmode::Read);
    rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{odom_topic, inv_topic}));
    rfid_sensor_model::ProgressBar progress("estimate_trajectory", static_cast<long long>(view.size()),
                                            quiet ? nullptr : stderr);
    std::vector<double> correction_ms;  // steps whose fingerprint had similarity candidates
    rfid_trajectory_pf::InventoryIntakeCounters intake;
    std::size_t messages = 0, odom_messages = 0;
    std::unique_ptr<std::ofstream> trace;
    if (args.count("--trace-out")) {
      trace = std::make_unique<std::ofstream>(args["--trace-out"]);
      *trace << "step,stamp,candidates,best_equ,candidate_stamp,n_eff,resampled,best_x,best_y\n";
    }
    const auto consume = [&](const std::vector<rfid_trajectory_pf::StepReport>& reports) {
      for (const auto& r : reports) {
        if (r.corrected) correction_ms.push_back(1e3 * r.correction_seconds);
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
        const auto& pose = odom->pose.pose;
        estimator.addOdometry(odom->header.stamp.toSec(),
                              {pose.position.x, pose.position.y, yawOf(pose.orientation)});
      } else if (auto inv = m.instantiate<rfid_msgs::Inventory>()) {
        rfid_sensor_model::InventoryRound round;
        if (rfid_trajectory_pf::intakeInventory(*inv, round, intake)) estimator.addInventory(round);
      }
      consume(estimator.process());
      progress.update(static_cast<long long>(++messages));
    }
    consume(estimator.process(true));
    progress.finish();
    if (!estimator.started()) throw std::runtime_error("no odometry on " + odom_topic + " in the bag");

    std::vector<rfid_sensor_model::StampedPose> out, odo;
    for (const auto& s : estimator.trajectory()) out.push_back(toTum(s));
    rfid_sensor_model::writeTum(args["--out"], out);
    if (args.count("--estimates-out")) {
      for (const auto kind : {rfid_trajectory_pf::TrajectoryEstimate::kBest, rfid_trajectory_pf::TrajectoryEstimate::kMean,
                              rfid_trajectory_pf::TrajectoryEstimate::kSmoothed}) {
        std::vector<rfid_sensor_model::StampedPose> poses;
        for (const auto& s : estimator.trajectory(kind)) poses.push_back(toTum(s));
        rfid_sensor_model::writeTum(args["--estimates-out"] + "." + rfid_trajectory_pf::trajectoryEstimateName(kind) + ".tum",
                                    poses);
      }
    }
    if (args.count("--odometry-out")) {
      for (const auto& s : estimator.odometryTrajectory()) odo.push_back(toTum(s));
      rfid_sensor_model::writeTum(args["--odometry-out"], odo);
    }

    const auto c = estimator.counters();
    const auto& oc = estimator.odometry().counters();
    const auto& tree = estimator.filter().tree();
    double last100 = 0.0;
    const std::size_t tail = std::min<std::size_t>(100, correction_ms.size());
    for (std::size_t i = correction_ms.size() - tail; i < correction_ms.size(); ++i) last100 += correction_ms[i];
    if (tail > 0) last100 /= tail;
    const auto density = estimator.fingerprintDensity();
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
         << ", \"steps\": " << c.steps << ", \"corrections\": " << c.corrections
         << ", \"resamplings\": " << c.resamplings << ", \"fingerprints\": " << estimator.filter().index().size()
         << ", \"mean_last100_correction_ms\": " << last100 << ", \"live_nodes\": " << tree.liveNodes()
         << ", \"pool_nodes\": " << tree.poolSize() << ", \"inventories\": " << c.inventories
         << ", \"inventories_invalid\": " << intake.rejected
         << ", \"inventories_out_of_order\": " << c.inventories_out_of_order
         << ", \"inventories_empty\": " << c.inventories_empty
         << ", \"inventories_no_odometry\": " << c.inventories_no_odometry
         << ", \"inventories_stale_odometry\": " << c.inventories_stale_odometry
         << ", \"reads_unknown_antenna\": " << c.reads_unknown_antenna + intake.dropped_reads << ", \"odometry_messages\": " << odom_messages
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
