// Offline twin of the rfid_tag_mapper node: the same TagMapper on a bag's /rfid/inventory, with antenna poses
// from the bag's tf (map -> antenna frame at each read's stamp), as fast as the CPU allows.
//   map_tags --bag run.bag --model model.yaml --out map.yaml [--dims 2|3] [--particles N] [--kld on|off]
//            [--negative on|off] [--antennas a,b] [--seed n] [...]  (--help lists all)
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sys/resource.h>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

#include <rfid_msgs/Inventory.h>
#include <rfid_sensor_model/AntennaModelFile.h>
#include <rfid_core/CommandLine.h>
#include <rfid_core/ProgressBar.h>
#include <rfid_core/TumTrajectory.h>
#include <rfid_sensor_model/ros/BagTfBuffer.h>
#include <rfid_sensor_model/ros/InventoryConversion.h>

#include "rfid_tag_mapper/TagMapFile.h"
#include "rfid_tag_mapper/TagMapper.h"

using namespace rfid_tag_mapper;

namespace {

// CPU seconds of this process (all threads): on a shared machine wall time says little.
double cpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

bool onOff(const rfid_core::CommandLine& cl, const std::string& name) {
  const std::string v = cl.get(name);
  if (v == "on") return true;
  if (v == "off") return false;
  throw rfid_core::CommandLineError("--" + name + " must be on or off, got '" + v + "'");
}

}  // namespace

int main(int argc, char** argv) {
  rfid_core::CommandLine cl("map_tags", "maps the tags of a bag with the rfid_tag_mapper core (offline twin)");
  cl.option("bag", "bag with /rfid/inventory, /tf, /tf_static", "", true);
  cl.option("model", "antenna model YAML (learn_antenna_model)", "", true);
  cl.option("out", "tag map YAML to write", "", true);
  cl.option("dims", "filter dimension: 3, or 2 (fixed height)", "3");
  cl.option("particles", "particles of a new tag (default 13000 in 3D, 1000 in 2D)", "");
  cl.option("kld", "KLD-sampling on|off", "on");
  cl.option("kld-epsilon", "KLD epsilon", "0.01");
  cl.option("kld-kmin", "KLD k_min", "1000");
  cl.option("kld-bin", "KLD bin edge (m)", "0.5");
  cl.option("negative", "negative information (Sect. VI) on|off", "on");
  cl.option("antennas", "comma-separated antenna frames to use (default: all)", "");
  cl.option("seed", "random seed", "0");
  cl.option("threads", "worker threads (the result does not depend on it)", "2");
  cl.option("z-min", "lowest height of a new 3D tag (m)", "0");
  cl.option("z-max", "highest height of a new 3D tag (m)", "3");
  cl.option("z-levels", "0: continuous heights; n >= 2: n equally spaced heights (Table I: 13 over 0..2.4)", "0");
  cl.option("fixed-height", "height of the 2D filter (m)", "1.0");
  cl.option("init-range", "x/y radius of a new tag (m); 0: the model's maximum range", "0");
  cl.option("exponent", "likelihood exponent in (0, 1]; 1: the paper's update", "1");
  cl.option("update", "decorrelated: a (tag, antenna) pair's reads over decorrelation-length of travel count as "
            "one observation (config/tag_mapper.yaml's default); paper: every read is independent (Liu et al.)",
            "decorrelated");
  cl.option("decorrelation-length", "m of antenna travel per independent observation (decorrelated update)", "2");
  cl.option("decorrelation-angle", "rad of antenna turn per independent observation (decorrelated update)", "0.5");
  cl.option("spread-floor", "cells: sd floor of the published covariance, times the model's cell edge / sqrt(12) "
            "(decorrelated update)", "6");
  cl.option("moved-after", "observations in a row (stretches of travel; paper: reads) that do not fit a mapped tag's estimate before it is flagged "
            "moved and re-mapped (0: off)", "3");
  cl.option("moved-p-detect", "p(d | estimate) below which a detection does not fit a mapped tag", "0.01");
  cl.option("min-update-distance", "m: update a tag from an antenna only after it moved this far since its last "
            "update of that tag; 0: every read (the paper)", "0");
  cl.option("truth", "TUM file with the true map -> base pose (<bag>.truth.tum): antenna poses from it and the "
            "bag's static base -> antenna tf instead of the bag's localisation (an oracle for experiments)", "");
  cl.option("base-frame", "robot frame of --truth", "base_link");
  cl.option("compact", "keep converged tags as compact Gaussians on|off", "off");
  cl.option("map-frame", "map frame", "map");
  cl.option("topic", "inventory topic", "/rfid/inventory");
  cl.flag("stats", "print one line of key=value statistics to stdout");
  try {
    if (!cl.parse(argc, argv)) {
      std::cout << cl.help();
      return 0;
    }
    TagMapperParams p;
    const int dims = static_cast<int>(cl.getInt("dims", 2, 3));
    p.filter.dims = dims == 2 ? FilterDims::k2D : FilterDims::k3D;
    p.filter.particles = cl.given("particles") ? static_cast<int>(cl.getInt("particles", 1, 10000000))
                                               : (dims == 2 ? 1000 : 13000);
    p.kld.enabled = onOff(cl, "kld");
    p.kld.epsilon = cl.getDouble("kld-epsilon", 1e-6, 1.0);
    p.kld.k_min = static_cast<int>(cl.getInt("kld-kmin", 1, 10000000));
    p.kld.bin_size = cl.getDouble("kld-bin", 0.01, 100.0);
    p.negative_information = onOff(cl, "negative");
    p.antennas = cl.getList("antennas");
    p.seed = static_cast<std::uint64_t>(cl.getInt("seed", 0, 1LL << 62));
    p.threads = static_cast<int>(cl.getInt("threads", 1, 64));
    p.batch_rounds = 256;
    p.filter.z_min = cl.getDouble("z-min", -100.0, 100.0);
    p.filter.z_max = cl.getDouble("z-max", -100.0, 100.0);
    p.filter.z_levels = static_cast<int>(cl.getInt("z-levels", 0, 1000));
    p.filter.fixed_height = cl.getDouble("fixed-height", -100.0, 100.0);
    p.filter.init_range = cl.getDouble("init-range", 0.0, 1000.0);
    p.likelihood_exponent = cl.getDouble("exponent", 1e-6, 1.0);
    p.filter.compact_enabled = onOff(cl, "compact");
    p.min_update_distance = cl.getDouble("min-update-distance", 0.0, 100.0);
    const std::string update = cl.get("update");
    if (update != "paper" && update != "decorrelated") {
      throw rfid_core::CommandLineError("--update must be paper or decorrelated, got '" + update + "'");
    }
    p.update = update == "paper" ? UpdateRule::kPaper : UpdateRule::kDecorrelated;
    p.decorrelation_length = cl.getDouble("decorrelation-length", 1e-3, 100.0);
    p.decorrelation_angle = cl.getDouble("decorrelation-angle", 1e-3, 10.0);
    p.spread_floor_cells = cl.getDouble("spread-floor", 0.0, 10.0);
    p.filter.moved_after = cl.getDouble("moved-after", 0.0, 1e6);
    p.filter.moved_p_detect = cl.getDouble("moved-p-detect", 0.0, 0.99);
    const bool stats_line = cl.given("stats");
    const auto get = [&](const std::string& k) { return cl.get(k); };
    const std::string map_frame = get("map-frame");
    const std::string topic = get("topic");

    auto model = std::make_shared<rfid_sensor_model::AntennaModel>(rfid_sensor_model::loadAntennaModel(get("model")));
    TagMapper mapper(p);
    mapper.setModel(model);

    std::vector<rfid_core::StampedPose> truth;
    if (!get("truth").empty()) truth = rfid_core::readTum(get("truth"));
    const std::string base_frame = get("base-frame");

    const auto wall_start = std::chrono::steady_clock::now();
    rfid_sensor_model::BagTfBuffer tf(get("bag"));
    rosbag::Bag bag(get("bag"), rosbag::bagmode::Read);
    rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{topic}));
    rfid_core::ProgressBar bar("map_tags", static_cast<long long>(view.size()));
    long long messages = 0, malformed = 0;
    double mapping_seconds = 0.0, mapping_cpu = 0.0;
    std::map<std::pair<std::string, double>, std::optional<Eigen::Isometry3d>> cache;
    const TagMapper::PoseLookup poses = [&](const std::string& frame, double stamp) {
      const auto key = std::make_pair(frame, stamp);
      auto it = cache.find(key);
      if (it != cache.end()) return it->second;
      Eigen::Isometry3d t;
      std::optional<Eigen::Isometry3d> out;
      if (truth.empty()) {
        if (tf.lookup(map_frame, frame, ros::Time(stamp), t)) out = t;
      } else {
        rfid_core::StampedPose base;
        if (rfid_core::interpolatePose(truth, stamp, base) &&
            tf.lookup(base_frame, frame, ros::Time(stamp), t)) {
          Eigen::Isometry3d map_base = Eigen::Isometry3d::Identity();
          map_base.linear() = base.orientation.normalized().toRotationMatrix();
          map_base.translation() = base.position;
          out = map_base * t;
        }
      }
      cache.emplace(key, out);
      return out;
    };
    for (const rosbag::MessageInstance& m : view) {
      const auto msg = m.instantiate<rfid_msgs::Inventory>();
      ++messages;
      if (!msg) continue;
      rfid_sensor_model::InventoryRound round;
      std::string error;
      if (!rfid_sensor_model::toInventoryRound(*msg, round, &error)) {
        if (malformed++ < 5) std::cerr << "map_tags: skipping malformed inventory: " << error << "\n";
        continue;
      }
      cache.clear();
      const auto t0 = std::chrono::steady_clock::now();
      const double c0 = cpuSeconds();
      mapper.processRound(round, poses);
      mapping_cpu += cpuSeconds() - c0;
      mapping_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      bar.update(messages);
    }
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpuSeconds();
    const auto estimates = mapper.estimates();
    mapping_cpu += cpuSeconds() - c0;
    mapping_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    bar.finish();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    saveTagMap(get("out"), estimates, map_frame);

    const auto& s = mapper.stats();
    struct rusage usage {};
    getrusage(RUSAGE_SELF, &usage);
    std::fprintf(stderr,
                 "map_tags: %zu tags from %lld rounds, %lld detections (+%lld non-detections) in %.2f s "
                 "(mapping %.2f s wall, %.2f s CPU: %.0f detections per CPU second); skipped reads: %lld unknown antenna, %lld no pose, "
                 "%lld bad RSS; %lld NaN RSS; %lld re-initialised; %lld found moved; %lld time jumps back; wrote %s\n",
                 estimates.size(), s.rounds, s.detections_applied, s.misses_applied, wall, mapping_seconds,
                 mapping_cpu, s.detections_applied / std::max(mapping_cpu, 1e-9), s.reads_unknown_antenna,
                 s.reads_no_pose, s.reads_bad_rss, s.reads_nan_rss, s.reinitializations, s.moves, s.time_jumps_back,
                 get("out").c_str());
    if (stats_line) {
      std::printf("tags=%zu rounds=%lld detections=%lld misses=%lld wall_s=%.4f mapping_s=%.4f "
                  "mapping_cpu_s=%.4f detections_per_cpu_s=%.1f particle_bytes=%zu peak_rss_kb=%ld no_pose=%lld malformed=%lld "
                  "detections_too_close=%lld misses_too_close=%lld moves=%lld\n",
                  estimates.size(), s.rounds, s.detections_applied, s.misses_applied, wall, mapping_seconds,
                  mapping_cpu, s.detections_applied / std::max(mapping_cpu, 1e-9), mapper.particleMemoryBytes(),
                  usage.ru_maxrss, s.reads_no_pose, malformed, s.detections_too_close, s.misses_too_close, s.moves);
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
