// Offline twin of the rfid_tag_mapper node: the same TagMapperPipeline on a bag, as fast as the CPU allows.
// The bag's messages go in in their recorded order with the clock at their record time (as rosbag play
// publishes them): /rfid/inventory through the same stale/future filter and queue, and, for
// pose_source amcl, /amcl_pose and /odom into the same AMCL∘odometry composition; a round is processed
// when the node would process it (its poses are there, or the clock is tf_wait past it). Antenna poses come
// from the bag's tf (the whole bag, so pose_source tf never waits).
//   map_tags --bag run.bag --model-file model.yaml --out map.yaml [--config config/tag_mapper.yaml]
//            [--<parameter> <value> ...]   every parameter of the node's table, '/' and '_' written as '-'
//            (--kld-delta 0.02); --help lists all. Flags override --config, which overrides the defaults.
//            The names used before (--kld.delta, --tf_wait, --model, --kld, --negative, ...) still work.
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sys/resource.h>

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <vector>
#include <sstream>
#include <stdexcept>
#include <string>

#include <rfid_msgs/Inventory.h>
#include <rfid_sensor_model/AntennaModelFile.h>
#include <rfid_sensor_model/TagWorld.h>
#include <rfid_core/CommandLine.h>
#include <rfid_core/DropCounters.h>
#include <rfid_core/ProgressBar.h>
#include <rfid_core/TumTrajectory.h>
#include <rfid_sensor_model/ros/BagTfBuffer.h>
#include <rfid_sensor_model/ros/InventoryConversion.h>

#include "rfid_tag_mapper/PhaseResidualLearner.h"
#include "rfid_tag_mapper/TagMapExport.h"
#include "../nodes/IsometryFromMsg.h"
#include "rfid_tag_mapper/TagMapFile.h"
#include "rfid_tag_mapper/TagMapperParameters.h"
#include "rfid_tag_mapper/TagMapperPipeline.h"

using namespace rfid_tag_mapper;

namespace {

// CPU seconds of this process (all threads): on a shared machine wall time says little.
double cpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// Flag names map_tags accepted before the table's --kld-delta form (scripts and tests use them): a table
// name as written ('_', '.' or '/': --tf_wait, --kld.delta) and the short names below.
const std::map<std::string, std::string>& oldFlagNames() {
  static const std::map<std::string, std::string> names{
      {"model", "model_file"},       {"kld", "kld/enabled"},        {"kld-kmin", "kld/k_min"},
      {"kld-bin", "kld/bin_size"},   {"negative", "negative_information"}, {"exponent", "likelihood_exponent"},
      {"compact", "compact/enabled"}, {"phase-outlier", "phase/outlier_probability"}};
  return names;
}

// argv with every old flag name replaced by the table's flag.
std::vector<std::string> withTableFlagNames(int argc, char** argv, const rfid_core::ParameterTable& table) {
  std::vector<std::string> args(argv, argv + argc);
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i].rfind("--", 0) != 0) continue;
    std::string name = args[i].substr(2), value;
    const auto eq = name.find('=');
    if (eq != std::string::npos) {
      value = name.substr(eq);
      name = name.substr(0, eq);
    }
    const auto old = oldFlagNames().find(name);
    if (old != oldFlagNames().end()) name = old->second;
    std::replace(name.begin(), name.end(), '.', '/');
    const std::string flag = rfid_core::ParameterTable::flagName(name);
    const rfid_core::ParameterEntry* entry = nullptr;
    for (const auto& e : table.entries()) {
      if (rfid_core::ParameterTable::flagName(e.name) == flag) entry = &e;
    }
    if (entry == nullptr) continue;
    args[i] = "--" + flag + value;
  }
  return args;
}

}  // namespace

int main(int argc, char** argv) {
  rfid_core::CommandLine cl("map_tags", "maps the tags of a bag with the rfid_tag_mapper pipeline (offline twin)");
  cl.option("bag", "bag with /rfid/inventory, /tf, /tf_static (and /amcl_pose, /odom for pose_source amcl)", "", true);
  cl.option("out", "tag map YAML to write", "", true);
  cl.option("config", "parameters YAML with the node's keys (config/tag_mapper.yaml); flags override it");
  // Defaults, then the node's parameter file (--config), then single flags: the node's table throughout.
  TagMapperParameters params;
  const rfid_core::ParameterTable table = params.table();
  table.declareFlags(cl);
  cl.option("truth", "TUM file with the true map -> base pose (<bag>.truth.tum): antenna poses from it and the "
            "bag's static base_frame -> antenna tf instead of the bag's localisation (an oracle for experiments)", "");
  cl.option("topic", "inventory topic", "/rfid/inventory");
  cl.option("csv", "also write the map as CSV (epc,x,y,z,sd_xy,sd_z,detections,first_seen,last_seen)", "");
  cl.option("particles-csv", "also write every tag's final particles as CSV (epc,x,y,z,weight; weights sum to 1 "
            "per tag; compact tags: none), to look at the clouds' shapes offline", "");
  cl.option("amcl-topic", "AMCL pose topic (pose_source amcl)", "/amcl_pose");
  cl.option("odom-topic", "odometry topic (pose_source amcl)", "/odom");
  cl.flag("stats", "print one line of key=value statistics to stdout");
  cl.option("learn-phase-model", "also learn a phase residual model (phase/model_file) from this bag's phase pairs at "
            "the tags' true positions (--world) and write it here; needs --observation phase or rss+phase", "");
  cl.option("world", "world YAML with the true tag positions (--learn-phase-model)", "");
  try {
    const std::vector<std::string> args = withTableFlagNames(argc, argv, table);
    std::vector<const char*> arg_pointers;
    for (const auto& a : args) arg_pointers.push_back(a.c_str());
    if (!cl.parse(static_cast<int>(arg_pointers.size()), arg_pointers.data())) {
      std::cout << cl.help();
      return 0;
    }
    if (cl.given("config")) loadTagMapperParameters(cl.get("config"), params);
    try {
      table.applyFlags(cl);
      params.validate();
    } catch (const rfid_core::ParameterError& e) {
      throw rfid_core::CommandLineError("--" + rfid_core::ParameterTable::flagName(e.name()) + ": " + e.problem());
    } catch (const std::invalid_argument& e) {
      throw rfid_core::CommandLineError(e.what());
    }
    if (params.outputs.model_file.empty()) throw rfid_core::CommandLineError("--model-file (or --model) is required");
    const bool stats_line = cl.given("stats");
    const auto get = [&](const std::string& k) { return cl.get(k); };
    const std::string topic = get("topic"), amcl_topic = get("amcl-topic"), odom_topic = get("odom-topic");
    const TagMapperPipelineParams& pp = params.pipeline;

    auto model = std::make_shared<rfid_sensor_model::AntennaModel>(rfid_sensor_model::loadAntennaModel(params.outputs.model_file));
    TagMapperPipeline pipeline(params.mapper, pp, model);
    rfid_core::DropCounters drops;
    for (const auto& kind : TagMapperPipeline::dropKinds()) drops.declare(kind);
    pipeline.onDrop([&](const std::string& kind, const std::string& detail, std::uint64_t n) {
      if (drops.add(kind, n) && !detail.empty()) std::cerr << "map_tags: dropped (" << kind << "): " << detail << "\n";
    });
    TagMapper& mapper = pipeline.mapper();

    // Learning the phase residual model: every pair's residual at the tag's true position, binned by the
    // weaker read's RSS (2 dB from -84 to -36 dBm; the outer bins take the rest) and the baseline.
    std::optional<PhaseResidualLearner> learner;
    std::optional<rfid_sensor_model::TagWorld> world;
    if (!get("learn-phase-model").empty()) {
      if (get("world").empty()) throw rfid_core::CommandLineError("--learn-phase-model needs --world");
      if (params.mapper.observation == ObservationModel::kRss) {
        throw rfid_core::CommandLineError("--learn-phase-model needs --observation phase or rss+phase");
      }
      world = rfid_sensor_model::TagWorld::read(get("world"));
      std::vector<double> rss_edges;
      for (double e = -84.0; e <= -36.0 + 1e-9; e += 2.0) rss_edges.push_back(e);
      learner.emplace(rss_edges, std::vector<double>{0.0, 0.03, 0.06, 0.1, 0.15, 0.2, 1e3});
      mapper.observePhasePairs([&](const std::string& epc, const PhasePairInput& pair) {
        const auto* truth = world->find(epc);
        if (truth == nullptr) return;
        learner->add(pair.rss, (pair.antenna_new - pair.antenna_old).norm(),
                     2.0 * M_PI / pair.period * (pair.dphi - pair.wavenumber * ((truth->position - pair.antenna_new).norm() -
                                                                                (truth->position - pair.antenna_old).norm())));
      });
    }

    std::vector<rfid_core::StampedPose> truth;
    if (!get("truth").empty()) truth = rfid_core::readTum(get("truth"));

    const auto wall_start = std::chrono::steady_clock::now();
    rfid_sensor_model::BagTfBuffer tf(get("bag"));
    const TagMapperPipeline::TfLookup bag_tf = [&](const std::string& target, const std::string& source,
                                                   double stamp) -> std::optional<Eigen::Isometry3d> {
      Eigen::Isometry3d t;
      if (tf.lookup(target, source, ros::Time(stamp), t)) return t;
      return std::nullopt;
    };
    rosbag::Bag bag(get("bag"), rosbag::bagmode::Read);
    std::vector<std::string> topics{topic};
    if (pipeline.amcl()) {
      topics.push_back(amcl_topic);
      topics.push_back(odom_topic);
    }
    rosbag::View view(bag, rosbag::TopicQuery(topics));
    rfid_core::ProgressBar bar("map_tags", static_cast<long long>(view.size()));
    long long messages = 0, malformed = 0, pose_resets = 0;
    double mapping_seconds = 0.0, mapping_cpu = 0.0;
    std::map<std::pair<std::string, double>, std::optional<Eigen::Isometry3d>> cache;
    const TagMapper::PoseLookup poses = [&](const std::string& frame, double stamp) {
      const auto key = std::make_pair(frame, stamp);
      auto it = cache.find(key);
      if (it != cache.end()) return it->second;
      std::optional<Eigen::Isometry3d> out;
      if (truth.empty()) {
        out = pipeline.antennaPose(frame, stamp, bag_tf);
      } else {
        rfid_core::StampedPose base;
        Eigen::Isometry3d t;
        if (rfid_core::interpolatePose(truth, stamp, base) && tf.lookup(pp.base_frame, frame, ros::Time(stamp), t)) {
          Eigen::Isometry3d map_base = Eigen::Isometry3d::Identity();
          map_base.linear() = base.orientation.normalized().toRotationMatrix();
          map_base.translation() = base.position;
          out = map_base * t;
        }
      }
      cache.emplace(key, out);
      return out;
    };
    // Phase baselines from the odometry (PhaseTrack.h): the antenna in odom_frame; none with --truth.
    const TagMapper::PoseLookup odometry_poses = truth.empty() ? pipeline.odometryPoses(bag_tf) : TagMapper::PoseLookup{};
    // A jump back in time: what the node does but clear its tf buffer (the bag's tf spans the whole bag).
    const auto resetPoses = [&] {
      ++pose_resets;
      pipeline.clearPoses();
      pipeline.resetStamp();
    };
    const auto addPose = [&](bool amcl_msg, double t, const Eigen::Isometry3d& pose) {
      const auto add = [&] { return amcl_msg ? pipeline.addAmcl(t, pose) : pipeline.addOdometry(t, pose); };
      if (add()) {
        resetPoses();
        add();
      }
    };
    // The node's worker: the oldest queued round goes as soon as it may (RoundQueue, readyToProcess).
    // `stopping`: the end of the bag, everything goes.
    const auto drain = [&](double now, bool stopping) {
      while (const QueuedRound* front = pipeline.queue().front()) {
        const bool forced = pipeline.queue().mustProcessNow(*front, stopping);
        const bool ready = pipeline.readyToProcess(*front, forced, now, false) ||
                           pipeline.posesReady(front->round, [](const std::string&, double) { return true; });
        if (!ready) break;
        const QueuedRound item = *pipeline.take();
        if (item.reset) {
          resetPoses();
          continue;
        }
        cache.clear();
        const auto t0 = std::chrono::steady_clock::now();
        const double c0 = cpuSeconds();
        pipeline.process(item.round, poses, odometry_poses);
        mapping_cpu += cpuSeconds() - c0;
        mapping_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      }
    };
    double now = 0.0;
    for (const rosbag::MessageInstance& m : view) {
      ++messages;
      now = m.getTime().toSec();
      pipeline.observeClock(now, now);  // wall time = bag time: the clock never stands still here
      if (m.getTopic() == topic) {
        const auto msg = m.instantiate<rfid_msgs::Inventory>();
        if (msg) {
          rfid_sensor_model::InventoryRound round;
          std::string error;
          if (!rfid_sensor_model::toInventoryRound(*msg, round, &error)) {
            if (malformed++ < 5) std::cerr << "map_tags: skipping malformed inventory: " << error << "\n";
            drops.add("malformed_inventory");
          } else {
            pipeline.addRound(std::move(round), now);
          }
        }
      } else if (m.getTopic() == amcl_topic) {
        if (const auto msg = m.instantiate<geometry_msgs::PoseWithCovarianceStamped>()) {
          addPose(true, msg->header.stamp.toSec(), toIso(msg->pose.pose));
        }
      } else if (m.getTopic() == odom_topic) {
        if (const auto msg = m.instantiate<nav_msgs::Odometry>()) {
          addPose(false, msg->header.stamp.toSec(), toIso(msg->pose.pose));
        }
      }
      drain(now, false);
      bar.update(messages);
    }
    drain(now, true);
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpuSeconds();
    const auto estimates = mapper.estimates();
    mapping_cpu += cpuSeconds() - c0;
    mapping_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    bar.finish();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    saveTagMap(get("out"), estimates, pp.map_frame);
    if (learner) {
      // 50 pairs per bin: the mean of cos theta to about +-0.1 where the residual is near uniform.
      const PhaseResidualModel learned = learner->fit(50);
      learned.save(get("learn-phase-model"), "map_tags --learn-phase-model on " + get("bag") + " (" +
                                                 std::to_string(learner->pairs()) + " pairs)");
      std::cerr << "map_tags: phase residual model from " << learner->pairs() << " pairs, wrote "
                << get("learn-phase-model") << "\n" << learned.table();
    }
    if (!get("csv").empty()) saveTagMapCsv(get("csv"), estimates);
    if (!get("particles-csv").empty()) {
      std::FILE* f = std::fopen(get("particles-csv").c_str(), "w");
      if (f == nullptr) throw std::runtime_error("cannot write " + get("particles-csv"));
      std::fprintf(f, "epc,x,y,z,weight\n");
      for (const auto& e : estimates) {
        const TagFilter* filter = mapper.filter(e.epc);
        if (filter == nullptr || filter->compact()) continue;
        const std::vector<double> w = filter->weights();
        for (int i = 0; i < filter->size(); ++i) {
          const Eigen::Vector3d p = filter->position(i);
          std::fprintf(f, "%s,%.4f,%.4f,%.4f,%.6g\n", e.epc.c_str(), p.x(), p.y(), p.z(), w[i]);
        }
      }
      if (std::fclose(f) != 0) throw std::runtime_error("cannot write " + get("particles-csv"));
    }

    const auto& s = mapper.stats();
    struct rusage usage {};
    getrusage(RUSAGE_SELF, &usage);
    std::fprintf(stderr,
                 "map_tags: %zu tags from %lld rounds, %lld detections (+%lld non-detections) in %.2f s "
                 "(mapping %.2f s wall, %.2f s CPU: %.0f detections per CPU second); skipped reads: %lld unknown antenna, %lld no pose, "
                 "%lld bad RSS; %lld NaN RSS; %lld re-initialised; %lld found moved; %lld time jumps back; poses from %s "
                 "(%lld pose resets); dropped: %s; wrote %s\n",
                 estimates.size(), s.rounds, s.detections_applied, s.misses_applied, wall, mapping_seconds,
                 mapping_cpu, s.detections_applied / std::max(mapping_cpu, 1e-9), s.reads_unknown_antenna,
                 s.reads_no_pose, s.reads_bad_rss, s.reads_nan_rss, s.reinitializations, s.moves, s.time_jumps_back,
                 pp.pose_source.c_str(), pose_resets, drops.summary().c_str(), get("out").c_str());
    if (stats_line) {
      std::printf("tags=%zu rounds=%lld detections=%lld misses=%lld wall_s=%.4f mapping_s=%.4f "
                  "mapping_cpu_s=%.4f detections_per_cpu_s=%.1f particle_bytes=%zu peak_rss_kb=%ld no_pose=%lld malformed=%lld "
                  "detections_too_close=%lld misses_too_close=%lld moves=%lld reads=%lld reads_other_shard=%lld "
                  "phase_pairs=%lld resamplings=%lld reads_phase_nan=%lld reads_phase_no_channel=%lld "
                  "dormant_thinned=%lld dormant_woken=%lld\n",
                  estimates.size(), s.rounds, s.detections_applied, s.misses_applied, wall, mapping_seconds,
                  mapping_cpu, s.detections_applied / std::max(mapping_cpu, 1e-9), mapper.particleMemoryBytes(),
                  usage.ru_maxrss, s.reads_no_pose, malformed, s.detections_too_close, s.misses_too_close, s.moves,
                  s.reads, s.reads_other_shard, s.phase_pairs, s.resamplings, s.reads_phase_nan,
                  s.reads_phase_no_channel, s.dormant_thinned, s.dormant_woken);
    }
  } catch (const rfid_core::CommandLineError& e) {
    std::cerr << e.what() << "\n" << cl.help();
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "map_tags: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
