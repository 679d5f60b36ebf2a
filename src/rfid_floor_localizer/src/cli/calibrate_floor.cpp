// calibrate_floor: the floor estimators' noise (detection radius and probability, latency, the rows of the
// Mecanum α) from a calibration drive, a bag of odometry and floor polls recorded while the robot drove
// straight lines over the tag floor (forwards and back, sideways, diagonally). Uses the floor map and the
// bag's tf for the antenna; no ground truth and no estimator. Writes a parameter file that localize_floor
// (--calibration) and the node (launch arg calibration_file) load on top of their configuration.
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>

#include "rfid_core/AtomicFile.h"
#include "rfid_core/CommandLine.h"
#include "rfid_floor_localizer/FloorCalibration.h"
#include "rfid_floor_localizer/FloorLocalizerConfig.h"
#include "FloorBagInputs.h"

using namespace rfid_floor_localizer;

int main(int argc, char** argv) {
  rfid_core::CommandLine cl(
      "calibrate_floor",
      "The floor localizer's noise parameters from a calibration drive (odometry + floor polls, no ground\n"
      "truth): writes a parameter file to load on top of the configuration (localize_floor --calibration).");
  cl.option("bag", "the calibration drive (odometry, floor reads, tf)", "", true);
  cl.option("out", "output parameter file (YAML)", "", true);
  cl.option("floor-map", "floor map YAML (or floor_map in --config)");
  cl.option("config", "base parameter file (config/floor_localizer.yaml): what the drive cannot fit is kept from it");
  declareTopicOptions(cl, false);
  FloorLocalizerConfig config;
  std::string bag_path, out_path;
  try {
    if (!cl.parse(argc, argv)) {
      std::cout << cl.help();
      return 0;
    }
    bag_path = cl.get("bag");
    out_path = cl.get("out");
    if (cl.given("config")) config = loadFloorLocalizerConfig(cl.get("config"), config);
    if (cl.given("floor-map")) config.floor_map = cl.get("floor-map");
    if (config.floor_map.empty()) throw std::invalid_argument("calibrate_floor: --floor-map (or floor_map in --config) is required");
    config.validate();
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n" << cl.help();
    return 2;
  }
  try {
    const FloorMap map = FloorMap::loadYaml(config.floor_map);
    std::string why;
    if (!antennaOffsetFromBag(bag_path, config.base_frame, config.antenna_frame, config.localizer.measurement.antenna_offset, &why)) {
      throw std::runtime_error(why + ": the passes need the antenna's place on the robot");
    }

    FloorCalibration calibration(map, config);
    std::size_t malformed = 0;
    FloorBagHandlers on;
    on.odometry = [&](double stamp, const PoseVector& pose) { calibration.addOdometry(stamp, pose); };
    on.poll = [&](double stamp, const std::vector<std::string>& uids) { calibration.addPoll(stamp, uids); };
    on.malformed = [&](const std::string&) { ++malformed; };
    readFloorBag(bag_path, topicsFrom(cl, false), on);
    const FloorCalibrationResult result = calibration.fit();
    rfid_core::writeFileAtomically(out_path, result.yaml(bag_path));
    std::cout << "calibrate_floor: " << result.summary();
    if (malformed || calibration.unknownUids()) {
      std::cout << "  ignored: " << malformed << " malformed inventories, " << calibration.unknownUids() << " UIDs not on the map\n";
    }
    std::cout << "  wrote " << out_path << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "calibrate_floor: " << e.what() << "\n";
    return 1;
  }
}
