// One experiment: the robot (drive, odometry noise, start, path), the AMCL stand-in, the readers with
// their antenna mounts, and when to stop. Schema: README.md "Scenario files".
#pragma once

#include "rfid_sim_reader/AmclStandIn.h"
#include "rfid_sim_reader/DiffDriveOdometry.h"
#include "rfid_sim_reader/HfReader.h"
#include "rfid_sim_reader/MecanumOdometry.h"
#include "rfid_sim_reader/PathFollower.h"
#include "rfid_sim_reader/PoseLog.h"
#include "rfid_sim_reader/BodyIncrement.h"
#include "rfid_sim_reader/UhfReaderParams.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <vector>

namespace rfid_sim_reader {

struct AntennaMount {
  std::string frame;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // base_link -> antenna
};

struct Scenario {
  std::string name;
  std::string file;
  std::string world;  // name or path; may be empty (then --world is required)
  double start_time = 1000.0;
  double max_duration = 3600.0;
  int min_inventories = 0;
  std::uint64_t environment_seed = 0;

  bool mecanum = false;
  double odom_rate = 50.0;
  Pose2 start;
  PathFollowerParams follower;
  DiffDriveNoise diff_noise;
  MecanumNoise mecanum_noise;
  std::vector<Eigen::Vector2d> waypoints;
  // path: {pose_log: <file>}: the true pose follows this recorded route (time-aligned: scenario time
  // start_time is the log's first pose) instead of the path follower.
  std::string pose_log_file;
  PoseLog pose_log;
  double pose_log_offset = 0.0;  // log time = scenario time + offset

  bool amcl_enabled = true;
  AmclParams amcl;

  bool has_uhf = false;
  UhfReaderParams uhf;
  std::vector<AntennaMount> uhf_antennas;

  bool has_hf = false;
  HfReaderParams hf;
  AntennaMount hf_antenna;
};

// Reads and validates a scenario file (rfid_core::ConfigError with file:line: problem).
Scenario loadScenario(const std::string& path);

// Waypoints of a square path with one corner at `origin`, rotated by `angle` (rad), clockwise or not.
std::vector<Eigen::Vector2d> squarePath(const Eigen::Vector2d& origin, double side, double angle, bool clockwise,
                                        int laps);
// Boustrophedon coverage of a rectangle with lanes along x, `spacing` apart.
std::vector<Eigen::Vector2d> lawnmowerPath(const Eigen::Vector2d& min, const Eigen::Vector2d& max, double spacing);

}  // namespace rfid_sim_reader
