// Raw read statistics of one recording (real or simulated, the same code for both): read rates, round
// timing, the RSS distribution and its dependence on distance and bearing, jitter at a standstill, the
// spatial correlation of RSS residuals, read runs against speed, detection probability against distance
// (only where empty rounds were recorded), range and phase. No estimator and no estimator's model is
// involved: what the calibration of the simulator is fitted to (README "Calibration").
#pragma once

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace rfid_sim_reader {

struct RecordedRead {
  double stamp = 0.0;
  std::string epc;
  std::string antenna;
  double rssi = std::numeric_limits<double>::quiet_NaN();
  double phase = std::numeric_limits<double>::quiet_NaN();
  double frequency = 0.0;
  // Filled from the recording's poses (the read_statistics CLI: tf). has_pose false: no pose at the stamp.
  bool has_pose = false;
  Eigen::Isometry3d antenna_pose = Eigen::Isometry3d::Identity();  // map -> antenna
  double base_speed = std::numeric_limits<double>::quiet_NaN();     // m/s
  double base_yaw_rate = std::numeric_limits<double>::quiet_NaN();  // rad/s
  Eigen::Vector2d base_xy = Eigen::Vector2d::Zero();
};

struct RecordedRound {
  double stamp = 0.0;  // end of the round
  std::vector<std::string> antennas;
  std::vector<RecordedRead> reads;
  // map -> antenna at the middle of the round, for the non-detections (antenna frame -> pose).
  std::map<std::string, Eigen::Isometry3d> antenna_poses;
};

struct Recording {
  std::vector<RecordedRound> rounds;
  std::map<std::string, Eigen::Vector3d> tags;  // upper-case EPC -> position in map (from a world)
};

struct StatisticsOptions {
  double visit_gap_s = 2.0;           // a tag not read for longer ends its read run (visit)
  double standstill_speed = 0.01;     // m/s: below this (and the yaw rate below) the robot stands still
  double standstill_yaw_rate = 0.02;  // rad/s
  int max_pair_reads = 4000;          // reads per tag/antenna pair used for the autocorrelation (evenly thinned)
  double detection_max_distance = 12.0;  // m: tags farther away are not counted as non-detections
};

// One statistic: a number, its unit, and the tolerance within which a simulated recording should match
// a real one (absolute, or relative when `relative`).
struct StatisticRow {
  std::string key;
  std::string label;
  std::string unit;
  double value = std::numeric_limits<double>::quiet_NaN();  // NaN: not measurable in this recording
  double tolerance = std::numeric_limits<double>::quiet_NaN();  // NaN: reported, not compared
  bool relative = false;
};

struct BinRow {
  double lo = 0.0;
  double hi = 0.0;
  long n = 0;
  double mean = std::numeric_limits<double>::quiet_NaN();
  double sd = std::numeric_limits<double>::quiet_NaN();
};

struct ReadStatistics {
  std::vector<StatisticRow> rows;
  std::vector<BinRow> rss_vs_distance;     // m bins: RSS mean/sd
  std::vector<BinRow> rss_vs_azimuth;      // deg bins in the antenna frame
  std::vector<BinRow> autocorrelation;     // m lag bins (same heading): mean = correlation of residuals, n = pairs
  std::vector<BinRow> angular_autocorrelation;  // deg bins of heading change (same place)
  std::vector<BinRow> detection;           // m bins: mean = detection probability, n = opportunities
  std::vector<BinRow> runs_vs_speed;       // m/s bins: mean = run duration s, sd = run length m, n = runs
  std::vector<BinRow> rss_histogram;       // 1 dB bins: n
  // Per read, for plots: stamp, epc, antenna, rssi, distance, azimuth, elevation (deg), speed, residual,
  // phase, frequency.
  struct ReadRow {
    double stamp, rssi, distance, azimuth_deg, elevation_deg, speed, residual, phase, frequency;
    std::string epc, antenna;
  };
  std::vector<ReadRow> reads;
  bool rounds_complete = false;  // empty rounds exist: non-detections known

  const StatisticRow* row(const std::string& key) const;
};

// Regroups the reads of a recording into windows of `window` s aligned to the first read (stamp = window
// end), as a driver adapter does; empty windows are kept only if the recording had empty rounds (then a
// silent window is a real non-detection). Antenna poses are not carried over (fill them again).
Recording regroupRounds(const Recording& in, double window);

ReadStatistics computeReadStatistics(const Recording& recording, const StatisticsOptions& options = {});

// Markdown table of one recording, or of two side by side with the difference and whether it is within
// the statistic's tolerance.
std::string markdownReport(const ReadStatistics& a, const std::string& name_a, const ReadStatistics* b = nullptr,
                           const std::string& name_b = "");

// CSV files for the plotting script: <prefix>.reads.csv, .bins.csv, .rows.csv.
void writeStatisticsCsv(const ReadStatistics& s, const std::string& prefix);

}  // namespace rfid_sim_reader
