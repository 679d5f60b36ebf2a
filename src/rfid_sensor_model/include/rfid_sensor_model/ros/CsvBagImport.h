// The offline importer of logs recorded outside ROS (issue #8; library rfid_sensor_model_ros): a read CSV
// (CsvReadLog) and a pose CSV (CsvPoseLog) become a bag that the estimators' offline twins and nodes read
// like a recording (doc/CONTRACTS.md): /rfid/inventory rounds cut by the same InventoryGrouper as
// inventory_adapter and convert_mercury_bag, /tf map -> base at every pose, /tf_static base -> antenna.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "rfid_sensor_model/InventoryGrouper.h"

namespace rfid_sensor_model {

// base -> antenna frame, as given on the command line.
struct AntennaMountSpec {
  std::string frame;
  double x = 0.0, y = 0.0, z = 0.0, roll = 0.0, pitch = 0.0, yaw = 0.0;  // m, rad
};

struct CsvBagImportOptions {
  CsvBagImportOptions() { grouper.reader = "csv"; }
  std::string reads, poses, out;
  std::string inventory_topic = "/rfid/inventory";
  std::string map_frame = "map";
  // The antenna column's values -> frames. Empty: the values are the frames. Otherwise every value in the
  // file must be mapped, and the rounds query every mapped frame.
  std::vector<std::pair<std::string, std::string>> antenna_frames;
  // One per antenna frame that the rounds query (required: without it no estimator can place a read).
  std::vector<AntennaMountSpec> antenna_tfs;
  // window, base_frame, reader, emit_empty_rounds, max_empty_rounds; `antennas` is filled by the import.
  InventoryGrouperParams grouper;
};

struct CsvBagImportReport {
  long long reads = 0, poses = 0, rounds = 0, late_reads = 0;
  long long reads_outside_poses = 0;  // before the first or after the last pose: no tf for them
  std::vector<std::string> frames;    // the antenna frames of the rounds
};

// Throws std::runtime_error: the loaders' "<file>:<line>: <problem>", or a naming of the option at fault
// (an unmapped antenna, a frame without --antenna-tf, an --antenna-tf for a frame no round queries).
CsvBagImportReport importCsvBag(const CsvBagImportOptions& options);

// "name=frame,name=frame": throws std::invalid_argument on an item without '=', an empty side or a name
// given twice.
std::vector<std::pair<std::string, std::string>> parseAntennaFrameMap(const std::string& text);
// "frame:x,y,z,yaw" or "frame:x,y,z,roll,pitch,yaw"; several separated by ';'. Throws std::invalid_argument.
std::vector<AntennaMountSpec> parseAntennaMounts(const std::string& text);

}  // namespace rfid_sensor_model
