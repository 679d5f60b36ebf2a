#include "rfid_sensor_model/AntennaModel.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rfid_sensor_model {

namespace {

void requireFinite(const std::vector<float>& values, const char* name) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw std::invalid_argument(std::string("AntennaModel: ") + name + "[" + std::to_string(i) +
                                  "] is not finite");
    }
  }
}

}  // namespace

AntennaModel::AntennaModel(ModelDims dims, ModelType type, const AntennaGrid& grid,
                           std::vector<float> p_detect, std::vector<float> rss_mean,
                           std::vector<float> rss_std, AntennaModelInfo info, double floor_probability)
    : dims_(dims),
      type_(type),
      grid_(grid),
      info_(std::move(info)),
      p_detect_(std::move(p_detect)),
      rss_mean_(std::move(rss_mean)),
      rss_std_(std::move(rss_std)),
      floor_probability_(floor_probability) {
  if (!grid_.min_corner.allFinite()) throw std::invalid_argument("AntennaModel: grid min_corner not finite");
  if (!grid_.cell_size.allFinite() || (grid_.cell_size.array() <= 0.0).any()) {
    throw std::invalid_argument("AntennaModel: grid cell_size must be finite and > 0 on every axis");
  }
  if ((grid_.cells.array() < 1).any()) {
    throw std::invalid_argument("AntennaModel: grid cells must be >= 1 on every axis");
  }
  if (dims_ == ModelDims::k2D && grid_.cells.z() != 1) {
    throw std::invalid_argument("AntennaModel: a 2D model needs cells.z == 1, got " +
                                std::to_string(grid_.cells.z()));
  }
  const long long expected =
      static_cast<long long>(grid_.cells.x()) * grid_.cells.y() * grid_.cells.z();
  if (expected > 100000000LL) throw std::invalid_argument("AntennaModel: grid has more than 1e8 cells");
  if (static_cast<long long>(p_detect_.size()) != expected) {
    throw std::invalid_argument("AntennaModel: p_detect has " + std::to_string(p_detect_.size()) +
                                " values, the grid has " + std::to_string(expected) + " cells");
  }
  if (!(floor_probability_ > 0.0 && floor_probability_ < 0.5)) {
    throw std::invalid_argument("AntennaModel: floor_probability must be in (0, 0.5), got " +
                                std::to_string(floor_probability_));
  }
  requireFinite(p_detect_, "p_detect");
  for (std::size_t i = 0; i < p_detect_.size(); ++i) {
    if (p_detect_[i] < 0.0f || p_detect_[i] > 1.0f) {
      throw std::invalid_argument("AntennaModel: p_detect[" + std::to_string(i) + "] = " +
                                  std::to_string(p_detect_[i]) + " is outside [0, 1]");
    }
  }
  const bool need_rss = type_ == ModelType::kCombined;
  for (const auto* rss : {&rss_mean_, &rss_std_}) {
    const char* name = rss == &rss_mean_ ? "rss_mean" : "rss_std";
    if (rss->empty() && !need_rss) continue;
    if (static_cast<long long>(rss->size()) != expected) {
      throw std::invalid_argument(std::string("AntennaModel: ") + name + " has " +
                                  std::to_string(rss->size()) + " values, the grid has " +
                                  std::to_string(expected) + " cells" +
                                  (need_rss ? " (required by the combined model)" : ""));
    }
    requireFinite(*rss, name);
  }
  for (std::size_t i = 0; i < rss_std_.size(); ++i) {
    if (!(rss_std_[i] > 0.0f)) {
      throw std::invalid_argument("AntennaModel: rss_std[" + std::to_string(i) + "] = " +
                                  std::to_string(rss_std_[i]) + " must be > 0");
    }
  }

  inv_cell_size_ = grid_.cell_size.cwiseInverse();
  nx_ = grid_.cells.x();
  ny_ = grid_.cells.y();
  nz_ = grid_.cells.z();

  // The tag can be anywhere in a cell, so the range bound uses the cell's farthest corner in x/y.
  max_range_ = 0.0;
  for (int c = 0; c < cellCount(); ++c) {
    if (p_detect_[c] <= floor_probability_) continue;
    const Eigen::Vector3d centre = cellCenter(c);
    const double fx = std::abs(centre.x()) + 0.5 * grid_.cell_size.x();
    const double fy = std::abs(centre.y()) + 0.5 * grid_.cell_size.y();
    max_range_ = std::max(max_range_, std::hypot(fx, fy));
  }
}

int AntennaModel::cellIndex(const Eigen::Vector3d& p) const {
  // Comparisons written so that NaN coordinates fall outside the grid.
  const double fx = (p.x() - grid_.min_corner.x()) * inv_cell_size_.x();
  if (!(fx >= 0.0 && fx < nx_)) return -1;
  const double fy = (p.y() - grid_.min_corner.y()) * inv_cell_size_.y();
  if (!(fy >= 0.0 && fy < ny_)) return -1;
  int iz = 0;
  if (dims_ == ModelDims::k3D) {
    const double fz = (p.z() - grid_.min_corner.z()) * inv_cell_size_.z();
    if (!(fz >= 0.0 && fz < nz_)) return -1;
    iz = static_cast<int>(fz);
  }
  return static_cast<int>(fx) + nx_ * (static_cast<int>(fy) + ny_ * iz);
}

Eigen::Vector3d AntennaModel::cellCenter(int cell) const {
  const int ix = cell % grid_.cells.x();
  const int iy = (cell / grid_.cells.x()) % grid_.cells.y();
  const int iz = cell / (grid_.cells.x() * grid_.cells.y());
  return grid_.min_corner +
         Eigen::Vector3d(ix + 0.5, iy + 0.5, iz + 0.5).cwiseProduct(grid_.cell_size);
}

double AntennaModel::detectionProbability(int cell) const {
  if (cell < 0 || cell >= cellCount()) return floor_probability_;
  return std::clamp(static_cast<double>(p_detect_[cell]), floor_probability_, 1.0 - floor_probability_);
}

double AntennaModel::detectionLikelihood(int cell, double rssi) const {
  const double p_d = detectionProbability(cell);
  if (type_ != ModelType::kCombined || std::isnan(rssi)) return p_d;
  // Outside the grid there is no RSS statistic: the floor density stands for "anything is possible".
  if (cell < 0 || cell >= cellCount()) return p_d * floor_probability_;
  const double sigma = rss_std_[cell];
  const double z = (rssi - rss_mean_[cell]) / sigma;
  constexpr double kInvSqrt2Pi = 0.39894228040143267794;
  const double density = kInvSqrt2Pi / sigma * std::exp(-0.5 * z * z);
  return std::max(density, floor_probability_) * p_d;  // Eq. 4 with Eq. 5
}

double AntennaModel::missLikelihood(int cell) const { return 1.0 - detectionProbability(cell); }

}  // namespace rfid_sensor_model
