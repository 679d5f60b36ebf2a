// generate_dataset --world <file|name> --scenario <file|name> --seed <n> --out <file.bag>
// Runs a scenario offline as fast as the CPU allows and writes the live topics (doc/CONTRACTS.md) into a
// bag, the true trajectory into <out>.truth.tum and a summary into <out>.info.yaml. Files are written
// under temporary names and renamed when complete.
#include "MessageConversion.h"
#include "rfid_core/ConfigError.h"
#include "rfid_core/TumTrajectory.h"
#include "rfid_core/CommandLine.h"
#include "rfid_sim_reader/SimRunConfig.h"
#include "rfid_sim_reader/DataPaths.h"
#include "rfid_sim_reader/Simulation.h"

#include <rosbag/bag.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>

using namespace rfid_sim_reader;

namespace {

void printTable(const std::string& title, rfid_core::ParameterTable table, const std::string& indent,
                const std::map<std::string, std::string>& sources = {}) {
  std::cout << indent << title << ":\n";
  for (const auto& e : table.entries()) {
    std::cout << indent << "  " << e.name << ": " << rfid_core::yamlText(e.get()) << "   # " << e.range << " " << e.doc;
    const auto src = sources.find(e.name);
    if (src != sources.end()) std::cout << "; source: " << src->second;
    std::cout << "\n";
  }
}

// The defaults of every preset and component, with ranges and sources: config/presets.yaml is this output.
void printPresets() {
  std::cout << "# Defaults of rfid_sim_reader (generate_dataset --print-presets > config/presets.yaml).\n"
               "# Scenario files override any of these by name (uhf_reader.parameters, hf_reader.parameters,\n"
               "# robot.follower, robot.odometry, amcl). Values: default   # [min, max] unit, source.\n";
  std::cout << "uhf_reader_presets:\n";
  for (const std::string& name : uhfReaderPresetNames()) {
    UhfReaderParams p = uhfReaderPreset(name);
    printTable(name, p.table(), "  ", p.sources);
    std::cout << "    channels_hz: [";
    for (std::size_t i = 0; i < p.channels_hz.size(); ++i) std::cout << (i ? ", " : "") << p.channels_hz[i];
    std::cout << "]   # Hz, the channels (set by hop_table unless it is custom); source: " << p.sources["channels_hz"] << "\n";
    std::cout << "    hop_table: " << p.hop_table << "   # fcc | etsi (ChannelHopper.h) | custom: channels_hz as given; source: "
              << p.sources["hop_table"] << "\n";
  }
  std::cout << "hf_reader_presets:\n";
  HfReaderParams hf = hfReaderPreset("kts_srr1356");
  printTable("kts_srr1356", hf.table(), "  ");
  PathFollowerParams f;
  printTable("follower", f.table(), "");
  DiffDriveNoise d;
  printTable("differential_odometry", d.table(), "");
  MecanumNoise m;
  printTable("mecanum_odometry", m.table(), "");
  AmclParams a;
  printTable("amcl", a.table(), "");
}

class BagSink : public SimulationSink {
 public:
  BagSink(rosbag::Bag& bag, const Scenario& s) : bag_(bag), scenario_(s) {}
  void odometry(const OdometrySample& o) override {
    const ros::Time t(o.stamp);
    bag_.write("/odom", t, toOdometry(o, "odom", "base_link"));
    tf2_msgs::TFMessage tf;
    tf.transforms.push_back(toTransform(o.odom, "odom", "base_link", o.stamp));
    bag_.write("/tf", t, tf);
    bag_.write("/ground_truth/odom", t, toGroundTruth(o, "map", "base_link"));
    if (scenario_.mecanum) bag_.write("/odom_coupling_error", t, toCouplingError(o, "base_link"));
    truth_.push_back(o);
  }
  void amcl(const AmclSample& a) override { bag_.write("/amcl_pose", ros::Time(a.stamp), toAmclPose(a, "map")); }
  void mapToOdom(const MapToOdomSample& m) override {
    tf2_msgs::TFMessage tf;
    tf.transforms.push_back(toTransform(m.map_to_odom, "map", "odom", m.stamp));
    bag_.write("/tf", ros::Time(m.stamp), tf);
  }
  void inventory(const SimInventory& inv) override {
    bag_.write("/rfid/inventory", ros::Time(inv.stamp),
               toInventory(inv, scenario_.uhf.model, scenario_.uhf_antennas, "base_link"));
  }
  void floorRead(const SimFloorRead& r) override {
    bag_.write("/rfid/floor_reads", ros::Time(r.stamp),
               toFloorReads(r, scenario_.hf.model, scenario_.hf_antenna.frame, "base_link"));
  }
  const std::vector<OdometrySample>& truth() const { return truth_; }

 private:
  rosbag::Bag& bag_;
  const Scenario& scenario_;
  std::vector<OdometrySample> truth_;
};

// The true poses as a TUM trajectory (map -> base_link).
void writeTruth(const std::string& path, const std::vector<OdometrySample>& samples) {
  std::vector<rfid_core::StampedPose> poses;
  poses.reserve(samples.size());
  for (const auto& s : samples) {
    rfid_core::StampedPose p;
    p.stamp = s.stamp;
    p.position = {s.truth.x, s.truth.y, 0.0};
    p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(s.truth.theta, Eigen::Vector3d::UnitZ()));
    poses.push_back(p);
  }
  rfid_core::writeTum(path, poses);
}

}  // namespace

int main(int argc, char** argv) {
  rfid_core::CommandLine cl("generate_dataset",
                            "simulates one run into a bag (+ .truth.tum, .info.yaml); names resolve to " +
                                packageDataDirectory() + "/{worlds,scenarios}/<name>.yaml");
  // --scenario, --world, --seed: the simulator nodes' own parameters (SimRunConfig), so a bag and a live run agree.
  SimRunConfig run;
  rfid_core::ParameterTable table = run.table();
  table.declareFlags(cl);
  cl.option("out", "bag to write", "", true);
  cl.flag("quiet", "no summary line");
  cl.flag("print-presets", "print every preset table (readers, antennas, odometry, AMCL) and exit");
  bool quiet = false;
  std::string out;
  try {
    // --print-presets needs nothing else: answer it before the required options are checked.
    for (int i = 1; i < argc; ++i) {
      if (std::string(argv[i]) == "--print-presets") {
        printPresets();
        return 0;
      }
    }
    if (!cl.parse(argc, argv)) {
      std::cout << cl.help();
      return 0;
    }
    table.applyFlags(cl);
    run.validate();
    out = cl.get("out");
    quiet = cl.given("quiet");
  } catch (const std::exception& e) {
    std::cerr << "generate_dataset: " << e.what() << "\n" << cl.help();
    return 2;
  }
  const std::uint64_t seed = run.seed;
  std::string world_arg = run.world;
  const std::string scenario_arg = run.scenario;
  try {
    const auto wall_start = std::chrono::steady_clock::now();
    const Scenario scenario = loadScenario(resolveScenario(scenario_arg));
    if (world_arg.empty()) world_arg = scenario.world;
    if (world_arg.empty()) throw rfid_core::ConfigError(scenario.file + ": scenario names no world; pass --world");
    const World world = loadWorld(resolveWorld(world_arg));
    const std::string tmp = out + ".tmp";
    rosbag::Bag bag(tmp, rosbag::bagmode::Write);
    bag.setCompression(rosbag::compression::LZ4);
    bag.write("/tf_static", ros::Time(scenario.start_time), staticAntennaTransforms(scenario, "base_link", scenario.start_time));
    BagSink sink(bag, scenario);
    Simulation sim(world, scenario, seed);
    const SimulationSummary sum = sim.run(sink);
    bag.close();
    writeTruth(out + ".truth.tum", sink.truth());
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    {
      std::ofstream info(out + ".info.yaml.tmp");
      info << "# summary of " << out << "\nworld: " << world.file << "\nscenario: " << scenario.file << "\nseed: " << seed
           << "\ntags: " << world.tags.size() << "\nstart: " << std::fixed << std::setprecision(3) << sum.start
           << "\nend: " << sum.end << "\ndistance_m: " << sum.distance << "\ninventories: " << sum.inventories
           << "\nreads: " << sum.reads << "\nghost_reads: " << sum.ghost_reads << "\nfloor_polls: " << sum.floor_polls
           << "\nfloor_detections: " << sum.floor_detections << "\namcl_updates: " << sum.amcl_updates
           << "\nodometry_samples: " << sum.odometry_samples << "\nfinal_truth: [" << sum.final_truth.x << ", "
           << sum.final_truth.y << ", " << sum.final_truth.theta << "]\nfinal_odom_in_map: ["
           << rfid_core::compose(scenario.start, sum.final_odom).x << ", " << rfid_core::compose(scenario.start, sum.final_odom).y << ", "
           << rfid_core::compose(scenario.start, sum.final_odom).theta << "]\nwall_time_s: " << wall << "\n";
    }
    std::rename((out + ".info.yaml.tmp").c_str(), (out + ".info.yaml").c_str());
    if (std::rename(tmp.c_str(), out.c_str()) != 0) throw rfid_core::ConfigError(out + ": cannot rename from " + tmp);
    if (!quiet)
      std::cout << "generate_dataset: " << out << ": " << sum.inventories << " inventories, " << sum.reads
                << " reads, " << sum.floor_polls << " floor polls (" << sum.floor_detections << " detections), "
                << std::fixed << std::setprecision(1) << sum.end - sum.start << " s simulated, " << sum.distance << " m, in "
                << std::setprecision(2) << wall << " s\n";
  } catch (const std::exception& e) {
    std::cerr << "generate_dataset: " << e.what() << "\n";
    std::remove((out + ".tmp").c_str());
    return 1;
  }
  return 0;
}
