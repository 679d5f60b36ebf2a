// import_csv: logs recorded outside ROS (a read CSV and a pose CSV, see CsvReadLog.h / CsvPoseLog.h) into a
// bag the offline twins and nodes read like a recording: /rfid/inventory rounds, /tf map -> base,
// /tf_static base -> antennas.
#include <iostream>
#include <string>
#include <vector>

#include "rfid_core/CommandLine.h"
#include "rfid_sensor_model/ros/CsvBagImport.h"

using namespace rfid_sensor_model;

int main(int argc, char** argv) {
  rfid_core::CommandLine cl("import_csv",
                 "Converts a read log 'time,epc,antenna,rssi[,phase,frequency]' and a pose log 'time,x,y,yaw'\n"
                 "(map -> base) into a bag: /rfid/inventory rounds cut by a time window (as inventory_adapter),\n"
                 "/tf map -> base at every pose, /tf_static base -> every antenna.");
  cl.option("reads", "read CSV: time (s), epc (hex), antenna, rssi (dBm)[, phase (rad), frequency (Hz)]", "", true);
  cl.option("poses", "pose CSV: time (s), x (m), y (m), yaw (rad) of the base in the map frame", "", true);
  cl.option("out", "output bag", "", true);
  cl.option("window", "round length (s)", "0.5");
  cl.option("antenna-frames", "name=frame,... for the antenna column (default: the values are the frames)", "");
  cl.option("antenna-tf", "frame:x,y,z,yaw or frame:x,y,z,roll,pitch,yaw (base -> antenna, m and rad); "
            "repeat the option or separate by ';', one per antenna frame", "");
  cl.option("base-frame", "robot base frame (header.frame_id of the rounds, child of the pose tf)", "base_link");
  cl.option("map-frame", "frame of the poses", "map");
  cl.option("reader", "Inventory.reader", "csv");
  cl.option("inventory-topic", "rfid_msgs/Inventory topic to write", "/rfid/inventory");
  cl.flag("emit-empty-rounds", "also write rounds without reads (only if the reader read continuously)");
  try {
    // rfid_core::CommandLine keeps one value per option; --antenna-tf may be repeated, so it is collected here.
    std::vector<const char*> args{argv[0]};
    std::string mounts;
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--antenna-tf" || a.rfind("--antenna-tf=", 0) == 0) {
        std::string value;
        if (a == "--antenna-tf") {
          if (i + 1 >= argc) throw rfid_core::CommandLineError("import_csv: --antenna-tf needs a value");
          value = argv[++i];
        } else {
          value = a.substr(std::string("--antenna-tf=").size());
        }
        mounts += (mounts.empty() ? "" : ";") + value;
        continue;
      }
      args.push_back(argv[i]);
    }
    if (!cl.parse(static_cast<int>(args.size()), args.data())) {
      std::cout << cl.help();
      return 0;
    }
    CsvBagImportOptions o;
    o.reads = cl.get("reads");
    o.poses = cl.get("poses");
    o.out = cl.get("out");
    o.inventory_topic = cl.get("inventory-topic");
    o.map_frame = cl.get("map-frame");
    o.grouper.window = cl.getDouble("window", 0.001, 3600.0);
    o.grouper.base_frame = cl.get("base-frame");
    o.grouper.reader = cl.get("reader");
    o.grouper.emit_empty_rounds = cl.given("emit-empty-rounds");
    try {
      o.antenna_frames = parseAntennaFrameMap(cl.get("antenna-frames"));
      o.antenna_tfs = parseAntennaMounts(mounts);
    } catch (const std::invalid_argument& e) {
      throw rfid_core::CommandLineError(std::string("import_csv: ") + e.what());
    }
    const CsvBagImportReport r = importCsvBag(o);
    std::cout << "import_csv: " << o.out << ": " << r.reads << " reads -> " << r.rounds << " rounds ("
              << r.late_reads << " late), " << r.poses << " poses, " << r.frames.size() << " antenna frames\n";
    if (r.reads_outside_poses > 0) {
      std::cerr << "import_csv: warning: " << r.reads_outside_poses
                << " reads lie before the first or after the last pose (no tf for them)\n";
    }
  } catch (const rfid_core::CommandLineError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "import_csv: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
