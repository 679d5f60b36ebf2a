#include "rfid_sensor_model/AntennaModelLearner.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rfid_sensor_model {

namespace {

void require(bool ok, const std::string& name, const std::string& range, double value) {
  if (!ok) {
    throw std::invalid_argument("AntennaModelLearner: " + name + " = " + std::to_string(value) + " must be " + range);
  }
}

}  // namespace

AntennaModelLearnerParams AntennaModelLearnerParams::defaults2D() {
  AntennaModelLearnerParams p;
  p.dims = ModelDims::k2D;
  p.grid.min_corner.z() = -10.0;
  p.grid.cell_size.z() = 20.0;
  p.grid.cells.z() = 1;
  return p;
}

void AntennaModelLearnerParams::validate() const {
  require(prior_strength >= 0.0 && std::isfinite(prior_strength), "prior_strength", "finite and >= 0",
          prior_strength);
  require(rss_prior_strength >= 0.0 && std::isfinite(rss_prior_strength), "rss_prior_strength",
          "finite and >= 0", rss_prior_strength);
  require(min_rss_std > 0.0 && std::isfinite(min_rss_std), "min_rss_std", "finite and > 0", min_rss_std);
  require(floor_probability > 0.0 && floor_probability < 0.5, "floor_probability", "in (0, 0.5)",
          floor_probability);
  for (int a = 0; a < 3; ++a) {
    require(grid.cell_size[a] > 0.0 && std::isfinite(grid.cell_size[a]), "grid.cell_size", "finite and > 0",
            grid.cell_size[a]);
    require(grid.cells[a] >= 1 && grid.cells[a] <= 10000, "grid.cells", "in [1, 10000]", grid.cells[a]);
  }
  require(dims == ModelDims::k3D || grid.cells.z() == 1, "grid.cells.z", "1 for a 2D model", grid.cells.z());
}

AntennaModelLearner::AntennaModelLearner(const AntennaModelLearnerParams& params) : params_(params) {
  params_.validate();
  const std::size_t n = static_cast<std::size_t>(params_.grid.cells.x()) * params_.grid.cells.y() *
                        params_.grid.cells.z();
  index_ = AntennaModel(params_.dims, ModelType::kDetection, params_.grid, std::vector<float>(n, 0.0f), {}, {});
  n_plus_.assign(n, 0);
  n_total_.assign(n, 0);
  rss_count_.assign(n, 0.0);
  rss_sum_.assign(n, 0.0);
  rss_sum_sq_.assign(n, 0.0);
}

bool AntennaModelLearner::add(const Eigen::Vector3d& tag_in_antenna, bool detected, double rssi) {
  const int c = index_.cellIndex(tag_in_antenna);
  if (c < 0) {
    ++outside_;
    return false;
  }
  ++observations_;
  ++n_total_[c];
  if (detected) {
    ++detections_;
    ++n_plus_[c];
    if (std::isfinite(rssi)) {
      rss_count_[c] += 1.0;
      rss_sum_[c] += rssi;
      rss_sum_sq_[c] += rssi * rssi;
    }
  }
  return true;
}

void AntennaModelLearner::addRssSample(const Eigen::Vector3d& tag_in_antenna, double rssi) {
  const int c = index_.cellIndex(tag_in_antenna);
  if (c < 0 || !std::isfinite(rssi)) return;
  rss_count_[c] += 1.0;
  rss_sum_[c] += rssi;
  rss_sum_sq_[c] += rssi * rssi;
}

AntennaModelCounts AntennaModelLearner::counts() const { return {n_plus_, n_total_}; }

AntennaModel AntennaModelLearner::learn(AntennaModelInfo info) const {
  if (observations_ == 0) throw std::runtime_error("AntennaModelLearner: no observation inside the grid");
  const int nx = params_.grid.cells.x(), ny = params_.grid.cells.y(), nz = params_.grid.cells.z();
  const std::size_t n = n_total_.size();
  const bool combined = params_.type == ModelType::kCombined;

  double global_count = 0.0, global_sum = 0.0, global_sum_sq = 0.0;
  for (std::size_t c = 0; c < n; ++c) {
    global_count += rss_count_[c];
    global_sum += rss_sum_[c];
    global_sum_sq += rss_sum_sq_[c];
  }
  if (combined && global_count < 1.0) {
    throw std::runtime_error("AntennaModelLearner: the combined model needs RSS values, but no detection "
                             "with a finite RSS was seen");
  }
  const double global_mean = global_count > 0.0 ? global_sum / global_count : 0.0;
  const double global_var =
      global_count > 1.0 ? std::max(global_sum_sq / global_count - global_mean * global_mean, 0.0)
                         : params_.min_rss_std * params_.min_rss_std;

  std::vector<float> p_detect(n), rss_mean, rss_std;
  if (combined) {
    rss_mean.resize(n);
    rss_std.resize(n);
  }
  const int dz = nz > 1 ? 1 : 0;
  for (int iz = 0; iz < nz; ++iz) {
    for (int iy = 0; iy < ny; ++iy) {
      for (int ix = 0; ix < nx; ++ix) {
        const std::size_t c = ix + static_cast<std::size_t>(nx) * (iy + static_cast<std::size_t>(ny) * iz);
        double nb_plus = 0.0, nb_total = 0.0, nb_count = 0.0, nb_sum = 0.0, nb_sum_sq = 0.0;
        for (int z = std::max(0, iz - dz); z <= std::min(nz - 1, iz + dz); ++z) {
          for (int y = std::max(0, iy - 1); y <= std::min(ny - 1, iy + 1); ++y) {
            for (int x = std::max(0, ix - 1); x <= std::min(nx - 1, ix + 1); ++x) {
              const std::size_t b = x + static_cast<std::size_t>(nx) * (y + static_cast<std::size_t>(ny) * z);
              nb_plus += n_plus_[b];
              nb_total += n_total_[b];
              nb_count += rss_count_[b];
              nb_sum += rss_sum_[b];
              nb_sum_sq += rss_sum_sq_[b];
            }
          }
        }
        const double prior_mean = nb_total > 0.0 ? nb_plus / nb_total : 0.0;
        const double m = params_.prior_strength;
        const double denominator = n_total_[c] + m;
        p_detect[c] = denominator > 0.0 ? static_cast<float>((n_plus_[c] + m * prior_mean) / denominator) : 0.0f;

        if (!combined) continue;
        double prior_mu = global_mean, prior_var = global_var;
        if (nb_count >= 2.0) {
          prior_mu = nb_sum / nb_count;
          prior_var = std::max(nb_sum_sq / nb_count - prior_mu * prior_mu, 0.0);
        }
        const double k = rss_count_[c];
        const double mr = params_.rss_prior_strength;
        double mu = prior_mu, var = prior_var;
        if (k + mr > 0.0 && k > 0.0) {
          const double cell_mu = rss_sum_[c] / k;
          const double cell_var = std::max(rss_sum_sq_[c] / k - cell_mu * cell_mu, 0.0);
          mu = (k * cell_mu + mr * prior_mu) / (k + mr);
          var = (k * cell_var + mr * prior_var) / (k + mr);
        }
        rss_mean[c] = static_cast<float>(mu);
        rss_std[c] = static_cast<float>(std::max(std::sqrt(var), params_.min_rss_std));
      }
    }
  }
  info.observations = observations_;
  if (info.smoothing.empty()) {
    info.smoothing = "beta prior towards the 3x3x3 neighbourhood rate, m = " + std::to_string(params_.prior_strength) +
                     "; rss shrinkage m = " + std::to_string(params_.rss_prior_strength) +
                     ", min std = " + std::to_string(params_.min_rss_std) + " dB";
  }
  return AntennaModel(params_.dims, params_.type, params_.grid, std::move(p_detect), std::move(rss_mean),
                      std::move(rss_std), std::move(info), params_.floor_probability);
}

}  // namespace rfid_sensor_model
