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
#include <rfid_sensor_model/ProgressBar.h>
#include <rfid_sensor_model/ros/BagTfBuffer.h>
#include <rfid_sensor_model/ros/InventoryConversion.h>

#include "rfid_tag_mapper/TagMapFile.h"
#include "rfid_tag_mapper/TagMapper.h"

using namespace rfid_tag_mapper;

namespace {

const char* kUsage = R"(usage: map_tags --bag <run.bag> --model <model.yaml> --out <map.yaml> [options]
  --dims 2|3             filter dimension (default 3); 2: fixed height
  --particles N          particles of a new tag (default 13000 in 3D, 1000 in 2D)
  --kld on|off           KLD-sampling (default on)
  --kld-epsilon e        KLD epsilon (default 0.01)
  --kld-kmin k           KLD k_min (default 1000)
  --kld-bin b            KLD bin edge, m (default 0.5)
  --negative on|off      negative information, Sect. VI (default on)
  --antennas a,b         antenna frames to use (default: all)
  --seed n               random seed (default 0)
  --threads n            worker threads (default 2; the result does not depend on it)
  --z-min z --z-max z    height range of a new 3D tag (default 0, 3)
  --z-levels n           n discrete heights instead of a continuous range (Table I uses 13 over 0..2.4)
  --fixed-height z       height of the 2D filter (default 1.0)
  --init-range r         x/y radius of a new tag, m (default: the model's maximum range)
  --exponent a           likelihood exponent in (0, 1] (default 1: the paper's update)
  --compact on|off       keep converged tags as compact Gaussians (default off)
  --map-frame f          (default map)
  --topic t              (default /rfid/inventory)
  --stats                print one line of key=value statistics to stdout
)";

// CPU seconds of this process (all threads): on a shared machine wall time says little.
double cpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

bool onOff(const std::string& name, const std::string& v) {
  if (v == "on" || v == "true" || v == "1") return true;
  if (v == "off" || v == "false" || v == "0") return false;
  throw std::invalid_argument(name + " must be on or off, got '" + v + "'");
}

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::map<std::string, std::string> args;
  bool stats_line = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    }
    if (a == "--stats") {
      stats_line = true;
      continue;
    }
    if (a.rfind("--", 0) != 0 || i + 1 >= argc) {
      std::cerr << "map_tags: unexpected argument '" << a << "'\n" << kUsage;
      return 2;
    }
    args[a.substr(2)] = argv[++i];
  }
  const auto get = [&](const std::string& k, const std::string& d = "") {
    auto it = args.find(k);
    return it == args.end() ? d : it->second;
  };
  for (const char* required : {"bag", "model", "out"}) {
    if (get(required).empty()) {
      std::cerr << "map_tags: --" << required << " is required\n" << kUsage;
      return 2;
    }
  }
  try {
    static const std::vector<std::string> known = {
        "bag", "model", "out", "dims", "particles", "kld", "kld-epsilon", "kld-kmin", "kld-bin", "negative",
        "antennas", "seed", "threads", "z-min", "z-max", "z-levels", "fixed-height", "init-range", "compact",
        "map-frame", "topic", "exponent"};
    for (const auto& [k, v] : args) {
      if (std::find(known.begin(), known.end(), k) == known.end()) throw std::invalid_argument("unknown option --" + k);
    }
    TagMapperParams p;
    const std::string dims = get("dims", "3");
    if (dims != "2" && dims != "3") throw std::invalid_argument("--dims must be 2 or 3");
    p.filter.dims = dims == "2" ? FilterDims::k2D : FilterDims::k3D;
    p.filter.particles = std::stoi(get("particles", dims == "2" ? "1000" : "13000"));
    p.kld.enabled = onOff("--kld", get("kld", "on"));
    p.kld.epsilon = std::stod(get("kld-epsilon", "0.01"));
    p.kld.k_min = std::stoi(get("kld-kmin", "1000"));
    p.kld.bin_size = std::stod(get("kld-bin", "0.5"));
    p.negative_information = onOff("--negative", get("negative", "on"));
    p.antennas = splitList(get("antennas"));
    p.seed = std::stoull(get("seed", "0"));
    p.threads = std::stoi(get("threads", "2"));
    p.batch_rounds = 256;
    p.filter.z_min = std::stod(get("z-min", "0"));
    p.filter.z_max = std::stod(get("z-max", "3"));
    p.filter.z_levels = std::stoi(get("z-levels", "0"));
    p.filter.fixed_height = std::stod(get("fixed-height", "1.0"));
    p.filter.init_range = std::stod(get("init-range", "0"));
    p.likelihood_exponent = std::stod(get("exponent", "1"));
    p.filter.compact_enabled = onOff("--compact", get("compact", "off"));
    const std::string map_frame = get("map-frame", "map");
    const std::string topic = get("topic", "/rfid/inventory");

    auto model = std::make_shared<rfid_sensor_model::AntennaModel>(rfid_sensor_model::loadAntennaModel(get("model")));
    TagMapper mapper(p);
    mapper.setModel(model);

    const auto wall_start = std::chrono::steady_clock::now();
    rfid_sensor_model::BagTfBuffer tf(get("bag"));
    rosbag::Bag bag(get("bag"), rosbag::bagmode::Read);
    rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{topic}));
    rfid_sensor_model::ProgressBar bar("map_tags", static_cast<long long>(view.size()));
    long long messages = 0, malformed = 0;
    double mapping_seconds = 0.0, mapping_cpu = 0.0;
    std::map<std::pair<std::string, double>, std::optional<Eigen::Isometry3d>> cache;
    const TagMapper::PoseLookup poses = [&](const std::string& frame, double stamp) {
      const auto key = std::make_pair(frame, stamp);
      auto it = cache.find(key);
      if (it != cache.end()) return it->second;
      Eigen::Isometry3d t;
      std::optional<Eigen::Isometry3d> out;
      if (tf.lookup(map_frame, frame, ros::Time(stamp), t)) out = t;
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
                 "%lld bad RSS; %lld NaN RSS; %lld re-initialised; %lld time jumps back; wrote %s\n",
                 estimates.size(), s.rounds, s.detections_applied, s.misses_applied, wall, mapping_seconds,
                 mapping_cpu, s.detections_applied / std::max(mapping_cpu, 1e-9), s.reads_unknown_antenna,
                 s.reads_no_pose, s.reads_bad_rss, s.reads_nan_rss, s.reinitializations, s.time_jumps_back,
                 get("out").c_str());
    if (stats_line) {
      std::printf("tags=%zu rounds=%lld detections=%lld misses=%lld wall_s=%.4f mapping_s=%.4f "
                  "mapping_cpu_s=%.4f detections_per_cpu_s=%.1f particle_bytes=%zu peak_rss_kb=%ld no_pose=%lld malformed=%lld\n",
                  estimates.size(), s.rounds, s.detections_applied, s.misses_applied, wall, mapping_seconds,
                  mapping_cpu, s.detections_applied / std::max(mapping_cpu, 1e-9), mapper.particleMemoryBytes(),
                  usage.ru_maxrss, s.reads_no_pose, malformed);
    }
  } catch (const std::exception& e) {
    std::cerr << "map_tags: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
