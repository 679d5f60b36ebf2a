#include "rfid_tag_mapper/PhaseLikelihood.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rfid_tag_mapper {

double PhaseNoiseModel::residualSd(double baseline, double wavenumber, double range) const {
  const double relative = baseline_sd_min + baseline_sd_per_m * baseline;
  // A common shift s of both antennas changes |x - a_new| - |x - a_old| by s . (u_old - u_new), u the unit
  // vectors towards the tag; |u_new - u_old| is about baseline / range, at most 2.
  const double common = position_sd * std::min(2.0, baseline / std::max(range, 0.3));
  const double distance_var = relative * relative + common * common;
  return std::sqrt(2.0 * phase_sd * phase_sd + wavenumber * wavenumber * distance_var);
}

double PhaseLikelihood::kappaFromSd(double sd) {
  if (!(sd >= 0.0)) throw std::invalid_argument("PhaseLikelihood::kappaFromSd: sd must be >= 0");
  const double r = std::exp(-0.5 * sd * sd);  // mean resultant length of a wrapped normal
  if (r < 0.53) return 2.0 * r + r * r * r + 5.0 * std::pow(r, 5) / 6.0;
  if (r < 0.85) return -0.4 + 1.39 * r + 0.43 / (1.0 - r);
  const double denom = r * r * r - 4.0 * r * r + 3.0 * r;
  return denom > 1e-9 ? std::min(1.0 / denom, 1e9) : 1e9;
}

double PhaseLikelihood::logBesselI0(double kappa) {
  if (kappa < 0.0) kappa = -kappa;
  if (kappa < 100.0) return std::log(std::cyl_bessel_i(0.0, kappa));
  // Asymptotic expansion: I0(k) ~ e^k / sqrt(2 pi k) (1 + 1/(8k) + 9/(128 k^2)).
  return kappa - 0.5 * std::log(2.0 * M_PI * kappa) + std::log1p(1.0 / (8.0 * kappa) + 9.0 / (128.0 * kappa * kappa));
}

PhaseLikelihood::PhaseLikelihood(double kappa, double outlier_probability)
    : kappa_(kappa), eps_(outlier_probability) {
  if (!(kappa >= 0.0) || !std::isfinite(kappa)) throw std::invalid_argument("PhaseLikelihood: kappa must be finite, >= 0");
  if (!(eps_ >= 0.0 && eps_ < 1.0)) throw std::invalid_argument("PhaseLikelihood: outlier probability must be in [0, 1)");
  // vonMises(theta) = exp(kappa (cos theta - 1)) / (2 pi I0(kappa) e^-kappa): no overflow at large kappa.
  log_norm_ = std::log(2.0 * M_PI) + logBesselI0(kappa_) - kappa_;
  for (int j = 0; j < kTableSize; ++j) {
    table_[j] = static_cast<float>(logDensity(2.0 * M_PI * (j + 0.5) / kTableSize));
  }
}

double PhaseLikelihood::logDensity(double theta) const {
  const double vm = std::exp(kappa_ * (std::cos(theta) - 1.0) - log_norm_);
  return std::log((1.0 - eps_) * vm + eps_ / (2.0 * M_PI));
}

double PhaseLikelihood::pairLogLikelihood(const PhasePairInput& pair, const Eigen::Vector3d& x, double kappa,
                                          double outlier_probability) {
  const double predicted = pair.wavenumber * ((x - pair.antenna_new).norm() - (x - pair.antenna_old).norm());
  const double theta = 2.0 * M_PI / pair.period * (pair.dphi - predicted);
  return PhaseLikelihood(kappa, outlier_probability).logDensity(theta);
}

float PhaseLikelihood::apply(const PhasePairInput& pair, int n, const std::int16_t* qx, const std::int16_t* qy,
                             const std::int16_t* qz, const Eigen::Vector3d& origin, double scale, float* log_w) const {
  // Offsets from the filter's origin keep the distances exact in float (metres of range, micrometres of error).
  const Eigen::Vector3f an = (pair.antenna_new - origin).cast<float>();
  const Eigen::Vector3f ao = (pair.antenna_old - origin).cast<float>();
  const float s = static_cast<float>(scale), k = static_cast<float>(pair.wavenumber);
  const float dphi = static_cast<float>(std::remainder(pair.dphi, pair.period));
  const float inv_period = static_cast<float>(1.0 / pair.period);
  const float w = pair.weight;
  const float* table = table_.data();
  float max_w = -std::numeric_limits<float>::infinity();
  for (int i = 0; i < n; ++i) {
    const float x = s * qx[i], y = s * qy[i], z = qz ? s * qz[i] : 0.0f;
    const float nx = x - an.x(), ny = y - an.y(), nz = z - an.z();
    const float ox = x - ao.x(), oy = y - ao.y(), oz = z - ao.z();
    const float d_new = std::sqrt(nx * nx + ny * ny + nz * nz);
    const float d_old = std::sqrt(ox * ox + oy * oy + oz * oz);
    const float t = (dphi - k * (d_new - d_old)) * inv_period;  // residual in periods
    const float frac = t - std::floor(t);                       // [0, 1]: theta / (2 pi)
    const int bin = std::min(static_cast<int>(frac * kTableSize), kTableSize - 1);
    const float lw = log_w[i] + w * table[bin];
    log_w[i] = lw;
    max_w = std::max(max_w, lw);
  }
  return max_w;
}

}  // namespace rfid_tag_mapper
