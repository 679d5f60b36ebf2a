// The learned antenna sensor model of Liu, Koch & Zell (Sect. IV): detection rate p(d | cell) and, for the
// combined model, the RSS mean and standard deviation per cell of a regular grid in the antenna's frame.
// Lookups are allocation-free and O(1): the tag mapper evaluates them for every particle of every update.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace rfid_sensor_model {

enum class ModelDims { k2D, k3D };
enum class ModelType { kDetection, kCombined };

// Regular grid in the antenna frame (x forward along boresight, y left, z up; REP 103).
struct AntennaGrid {
  Eigen::Vector3d min_corner{-2.0, -4.0, -2.0};  // m, corner of cell (0,0,0)
  Eigen::Vector3d cell_size{0.25, 0.25, 0.25};   // m
  Eigen::Vector3i cells{40, 32, 16};             // count per axis; cells.z() == 1 for 2D models
};

// What the file header records about how the model was learned.
struct AntennaModelInfo {
  std::string source;        // bag or log the model was learned from
  std::string created;       // ISO 8601 date
  std::string antennas;      // antenna frame(s) whose observations were pooled
  std::string smoothing;     // how sparse cells were treated
  long long observations = 0;
};

class AntennaModel {
 public:
  AntennaModel() = default;
  static constexpr double kDefaultFloorProbability = 1e-3;

  // p_detect, rss_mean, rss_std: one value per cell, index = ix + nx * (iy + ny * iz). rss_* may be empty
  // for a detection-only model. Throws std::invalid_argument on wrong sizes or non-finite values.
  // floor_probability in (0, 0.5): p(d) is clamped to [floor, 1 - floor] at lookup, the RSS density of the
  // combined model to >= floor (per dB), so that one surprising reading never zeroes a particle.
  AntennaModel(ModelDims dims, ModelType type, const AntennaGrid& grid, std::vector<float> p_detect,
               std::vector<float> rss_mean, std::vector<float> rss_std, AntennaModelInfo info = {},
               double floor_probability = kDefaultFloorProbability);

  ModelDims dims() const { return dims_; }
  ModelType type() const { return type_; }
  const AntennaGrid& grid() const { return grid_; }
  const AntennaModelInfo& info() const { return info_; }
  int cellCount() const { return static_cast<int>(p_detect_.size()); }

  // Cell holding point p (antenna frame, m), or -1 outside the grid. A 2D model ignores p.z().
  int cellIndex(const Eigen::Vector3d& p) const;
  // Centre of a cell (antenna frame, m).
  Eigen::Vector3d cellCenter(int cell) const;

  // p(d | cell); outside the grid (cell < 0) the model's floor probability.
  double detectionProbability(int cell) const;
  // p(m | cell) for a detection with RSS `rssi` (dBm): Eq. 4, p(s | d, cell) p(d | cell) for the combined
  // model, p(d | cell) for the detection model or when rssi is NaN. Never exactly zero.
  double detectionLikelihood(int cell, double rssi) const;
  // p(m- | cell) = 1 - p(d | cell) (Eq. 8), never exactly zero.
  double missLikelihood(int cell) const;

  // Largest distance from the antenna (in x/y) at which p(d) exceeds the floor: bounds new tags' particles.
  double maxRange() const { return max_range_; }
  double floorProbability() const { return floor_probability_; }

  const std::vector<float>& pDetect() const { return p_detect_; }
  const std::vector<float>& rssMean() const { return rss_mean_; }
  const std::vector<float>& rssStd() const { return rss_std_; }

 private:
  ModelDims dims_ = ModelDims::k3D;
  ModelType type_ = ModelType::kDetection;
  AntennaGrid grid_;
  AntennaModelInfo info_;
  std::vector<float> p_detect_, rss_mean_, rss_std_;
  Eigen::Vector3d inv_cell_size_{4.0, 4.0, 4.0};
  int nx_ = 0, ny_ = 0, nz_ = 0;  // 0 for a default-constructed model: every lookup is outside the grid
  double max_range_ = 0.0;
  double floor_probability_ = kDefaultFloorProbability;
};

}  // namespace rfid_sensor_model
