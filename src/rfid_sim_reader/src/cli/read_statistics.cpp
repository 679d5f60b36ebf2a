// read_statistics --bag <run.bag> [--world <world.yaml|name>] [--compare <other.bag> [--compare-world <w>]]
//                 [--window <s>] [--name <label>] [--compare-name <label>] [--csv-dir <dir>] [--out <report.md>]
// The raw read statistics of a recording (rfid_msgs/Inventory on /rfid/inventory, poses from /tf and
// /tf_static), identical for a real bag (e.g. made by rfid_sensor_model's import_csv) and a simulated one
// (generate_dataset): a Markdown table, and CSV files for scripts/plot_read_statistics.py. No estimator is
// involved. With --compare the two recordings are shown side by side with each statistic's tolerance.
#include "rfid_core/ConfigError.h"
#include "rfid_sim_reader/DataPaths.h"
#include "rfid_sim_reader/ReadStatistics.h"
#include "rfid_sim_reader/World.h"

#include <rfid_msgs/Inventory.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <tf2_msgs/TFMessage.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

using namespace rfid_sim_reader;

namespace {

// Every transform of the bag by child frame (tf is a tree: one parent per child), interpolated in time.
// A small purpose-built store: tf2::BufferCore searches its caches linearly, which is slow on a whole bag.
class TransformTimeline {
 public:
  void add(const geometry_msgs::TransformStamped& t, bool is_static) {
    Edge& e = edges_[t.child_frame_id];
    e.parent = t.header.frame_id;
    e.is_static = e.is_static || is_static;
    Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
    iso.translation() << t.transform.translation.x, t.transform.translation.y, t.transform.translation.z;
    const auto& q = t.transform.rotation;
    iso.linear() = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
    e.samples.push_back({t.header.stamp.toSec(), iso});
  }
  void finish() {
    for (auto& kv : edges_)
      std::stable_sort(kv.second.samples.begin(), kv.second.samples.end(),
                       [](const Sample& a, const Sample& b) { return a.t < b.t; });
  }
  bool has(const std::string& frame) const {
    if (edges_.count(frame)) return true;
    for (const auto& kv : edges_)
      if (kv.second.parent == frame) return true;
    return false;
  }
  // target -> source at time t; false if the chain is broken or t lies outside a dynamic edge's samples.
  bool lookup(const std::string& target, const std::string& source, double t, Eigen::Isometry3d& out) const {
    Eigen::Isometry3d acc = Eigen::Isometry3d::Identity();  // target -> source once the walk reaches target
    std::string frame = source;
    for (int depth = 0; depth < 32; ++depth) {
      if (frame == target) {
        out = acc;
        return true;
      }
      const auto it = edges_.find(frame);
      if (it == edges_.end()) return false;
      Eigen::Isometry3d step;
      if (!it->second.at(t, step)) return false;
      acc = step * acc;
      frame = it->second.parent;
    }
    return false;
  }

 private:
  struct Sample {
    double t;
    Eigen::Isometry3d pose;
  };
  struct Edge {
    std::string parent;
    bool is_static = false;
    std::vector<Sample> samples;
    bool at(double t, Eigen::Isometry3d& out) const {
      if (samples.empty()) return false;
      if (is_static) {
        out = samples.back().pose;
        return true;
      }
      constexpr double kSlack = 0.1;  // s: a read just before the first / after the last pose
      if (t < samples.front().t - kSlack || t > samples.back().t + kSlack) return false;
      auto hi = std::lower_bound(samples.begin(), samples.end(), t, [](const Sample& s, double x) { return s.t < x; });
      if (hi == samples.begin()) {
        out = hi->pose;
        return true;
      }
      if (hi == samples.end()) {
        out = samples.back().pose;
        return true;
      }
      const auto lo = hi - 1;
      const double f = hi->t > lo->t ? (t - lo->t) / (hi->t - lo->t) : 0.0;
      out = Eigen::Isometry3d::Identity();
      out.translation() = (1.0 - f) * lo->pose.translation() + f * hi->pose.translation();
      out.linear() = Eigen::Quaterniond(lo->pose.linear()).slerp(f, Eigen::Quaterniond(hi->pose.linear())).toRotationMatrix();
      return true;
    }
  };
  std::map<std::string, Edge> edges_;
};

struct Loaded {
  Recording recording;
  TransformTimeline tf;
  std::string base_frame;
};

Loaded loadBag(const std::string& path, const std::string& topic) {
  Loaded l;
  rosbag::Bag bag;
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const std::exception& e) {
    throw rfid_core::ConfigError(path + ": cannot open bag: " + e.what());
  }
  rosbag::View view(bag);
  long inventories = 0;
  for (const rosbag::MessageInstance& m : view) {
    if (m.getTopic() == topic) {
      const auto inv = m.instantiate<rfid_msgs::Inventory>();
      if (!inv) throw rfid_core::ConfigError(path + ": " + topic + " is not rfid_msgs/Inventory");
      ++inventories;
      RecordedRound r;
      r.stamp = inv->header.stamp.toSec();
      r.antennas = inv->antennas;
      if (l.base_frame.empty()) l.base_frame = inv->header.frame_id;
      for (const auto& read : inv->reads) {
        RecordedRead x;
        x.stamp = read.stamp.isZero() ? r.stamp : read.stamp.toSec();
        x.epc = read.epc;
        std::transform(x.epc.begin(), x.epc.end(), x.epc.begin(), ::toupper);
        x.antenna = read.antenna;
        x.rssi = read.rssi;
        x.phase = read.phase;
        x.frequency = read.frequency;
        r.reads.push_back(x);
      }
      l.recording.rounds.push_back(std::move(r));
    } else if (m.getTopic() == "/tf" || m.getTopic() == "/tf_static") {
      const auto tf = m.instantiate<tf2_msgs::TFMessage>();
      if (!tf) continue;
      for (const auto& t : tf->transforms) l.tf.add(t, m.getTopic() == "/tf_static");
    }
  }
  if (inventories == 0) throw rfid_core::ConfigError(path + ": no rfid_msgs/Inventory on " + topic);
  l.tf.finish();
  std::stable_sort(l.recording.rounds.begin(), l.recording.rounds.end(),
                   [](const RecordedRound& a, const RecordedRound& b) { return a.stamp < b.stamp; });
  return l;
}

// Antenna poses in the map frame for every read and round, base speed from the odometry frame if the
// bag has one (AMCL corrections would show up as motion), else from the map frame.
void attachPoses(Loaded& l, const std::string& map_frame) {
  const std::string speed_frame = l.tf.has("odom") ? "odom" : map_frame;
  const std::string base = l.base_frame.empty() ? "base_link" : l.base_frame;
  auto motion = [&](double t, double& speed, double& yaw_rate) {
    constexpr double h = 0.25;
    const double candidates[3][2] = {{t - h, t + h}, {t - 2 * h, t}, {t, t + 2 * h}};
    for (const auto& c : candidates) {
      Eigen::Isometry3d a, b;
      if (l.tf.lookup(speed_frame, base, c[0], a) && l.tf.lookup(speed_frame, base, c[1], b)) {
        speed = (b.translation() - a.translation()).head<2>().norm() / (c[1] - c[0]);
        const double ya = std::atan2(a.linear()(1, 0), a.linear()(0, 0));
        const double yb = std::atan2(b.linear()(1, 0), b.linear()(0, 0));
        yaw_rate = std::atan2(std::sin(yb - ya), std::cos(yb - ya)) / (c[1] - c[0]);
        return;
      }
    }
  };
  for (auto& r : l.recording.rounds) {
    // Non-detections are placed at the middle of the round (the previous round's end to this one's).
    for (const auto& a : r.antennas) {
      Eigen::Isometry3d p;
      if (l.tf.lookup(map_frame, a, r.stamp, p)) r.antenna_poses[a] = p;
    }
    for (auto& read : r.reads) {
      read.has_pose = l.tf.lookup(map_frame, read.antenna, read.stamp, read.antenna_pose);
      Eigen::Isometry3d b;
      if (l.tf.lookup(map_frame, base, read.stamp, b)) read.base_xy = b.translation().head<2>();
      motion(read.stamp, read.base_speed, read.base_yaw_rate);
    }
  }
}

std::map<std::string, Eigen::Vector3d> worldTags(const std::string& arg) {
  std::map<std::string, Eigen::Vector3d> tags;
  if (arg.empty()) return tags;
  const World w = loadWorld(resolveWorld(arg));
  for (const Tag& t : w.tags) tags[t.epc] = t.position;
  return tags;
}

ReadStatistics measure(const std::string& bag, const std::string& world, double window, const std::string& topic,
                       const std::string& map_frame) {
  Loaded l = loadBag(bag, topic);
  if (window > 0.0) l.recording = regroupRounds(l.recording, window);
  l.recording.tags = worldTags(world);
  attachPoses(l, map_frame);
  return computeReadStatistics(l.recording);
}

void usage() {
  std::cerr << "usage: read_statistics --bag <run.bag> [--world <world.yaml|name>] [--compare <other.bag>]\n"
               "         [--compare-world <world>] [--window <s>] [--name <label>] [--compare-name <label>]\n"
               "         [--csv-dir <dir>] [--out <report.md>] [--inventory-topic /rfid/inventory] [--map-frame map]\n"
               "  --window regroups the reads of both bags into windows of that length (as inventory_adapter and\n"
               "  import_csv do), so that a reader's rounds and a driver's windows compare like with like.\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::string bag, world, compare, compare_world, name = "A", compare_name = "B", csv_dir, out;
  std::string topic = "/rfid/inventory", map_frame = "map";
  double window = 0.0;
  bool compare_world_set = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "read_statistics: " << a << " needs a value\n";
        usage();
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--bag") bag = value();
    else if (a == "--world") world = value();
    else if (a == "--compare") compare = value();
    else if (a == "--compare-world") { compare_world = value(); compare_world_set = true; }
    else if (a == "--window") {
      const std::string v = value();
      try {
        window = std::stod(v);
      } catch (const std::exception&) {
        window = -1.0;
      }
      if (!(window > 0.0 && window <= 3600.0)) {
        std::cerr << "read_statistics: --window must be in (0, 3600] s, got '" << v << "'\n";
        return 2;
      }
    }
    else if (a == "--name") name = value();
    else if (a == "--compare-name") compare_name = value();
    else if (a == "--csv-dir") csv_dir = value();
    else if (a == "--out") out = value();
    else if (a == "--inventory-topic") topic = value();
    else if (a == "--map-frame") map_frame = value();
    else if (a == "-h" || a == "--help") { usage(); return 0; }
    else {
      std::cerr << "read_statistics: unknown argument '" << a << "'\n";
      usage();
      return 2;
    }
  }
  if (bag.empty()) {
    usage();
    return 2;
  }
  if (!compare_world_set) compare_world = world;
  try {
    const ReadStatistics a = measure(bag, world, window, topic, map_frame);
    ReadStatistics b;
    if (!compare.empty()) b = measure(compare, compare_world, window, topic, map_frame);
    const std::string report = markdownReport(a, name, compare.empty() ? nullptr : &b, compare_name);
    std::cout << report;
    if (!out.empty()) {
      std::ofstream f(out);
      if (!f) throw rfid_core::ConfigError(out + ": cannot write");
      f << report;
    }
    if (!csv_dir.empty()) {
      writeStatisticsCsv(a, csv_dir + "/" + name);
      if (!compare.empty()) writeStatisticsCsv(b, csv_dir + "/" + compare_name);
    }
  } catch (const std::exception& e) {
    std::cerr << "read_statistics: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
