// The antenna model's file: YAML, versioned, with a header of metadata and the per-cell arrays.
//
//   format: rfid_sensor_model/antenna_model
//   version: 1
//   dims: 3                      # 2 or 3
//   type: combined               # detection or combined
//   floor_probability: 0.001
//   grid: {min_corner: [x, y, z], cell_size: [x, y, z], cells: [nx, ny, nz]}
//   info: {source: ..., created: ..., antennas: ..., smoothing: ..., observations: n}
//   p_detect: [...]              # nx*ny*nz values in [0, 1], index ix + nx * (iy + ny * iz)
//   rss_mean: [...]              # dBm, combined model only
//   rss_std: [...]               # dB, > 0, combined model only
//   detections: [...]            # optional: n+ per cell (what the model was learned from)
//   observations: [...]          # optional: n+ + n- per cell
#pragma once

#include <string>
#include <vector>

#include "rfid_sensor_model/AntennaModel.h"

namespace rfid_sensor_model {

constexpr int kAntennaModelFileVersion = 1;

// Per-cell counts the learner saw; saved beside the model for plots and diagnosis, not needed for lookup.
struct AntennaModelCounts {
  std::vector<long long> detections;    // n+
  std::vector<long long> observations;  // n+ + n-
};

// Writes `path` via a temporary file and a rename. Throws std::runtime_error naming the file.
void saveAntennaModel(const std::string& path, const AntennaModel& model,
                      const AntennaModelCounts& counts = {});
// Throws std::runtime_error "<file>[:<line>]: <problem>" on a missing file, wrong format or version,
// unknown or missing keys, wrong array sizes, non-finite or out-of-range values.
AntennaModel loadAntennaModel(const std::string& path, AntennaModelCounts* counts = nullptr);

}  // namespace rfid_sensor_model
