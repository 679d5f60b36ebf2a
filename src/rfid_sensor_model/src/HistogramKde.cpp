#include "rfid_sensor_model/HistogramKde.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rfid_sensor_model {

HistogramKde::HistogramKde(double bin_width, int bins) : bin_width_(bin_width) {
  if (!(bin_width > 0.0) || !std::isfinite(bin_width)) {
    throw std::invalid_argument("HistogramKde: bin_width must be finite and > 0");
  }
  if (bins < 1) throw std::invalid_argument("HistogramKde: bins must be >= 1, got " + std::to_string(bins));
  bins_.assign(bins, 0.0);
}

void HistogramKde::add(double x, double weight) {
  const double f = x / bin_width_;
  const int last = static_cast<int>(bins_.size()) - 1;
  const int b = f <= 0.0 ? 0 : (f >= last ? last : static_cast<int>(f));
  bins_[b] += weight;
  count_ += weight;
  sum_ += weight * x;
  sum_sq_ += weight * x * x;
}

double HistogramKde::mean() const { return count_ > 0.0 ? sum_ / count_ : 0.0; }

double HistogramKde::stddev() const {
  if (count_ <= 0.0) return 0.0;
  const double m = mean();
  return std::sqrt(std::max(sum_sq_ / count_ - m * m, 0.0));
}

double HistogramKde::normalReferenceBandwidth() const {
  if (count_ < 2.0) return 0.0;
  return 1.06 * stddev() * std::pow(count_, -0.2);
}

std::vector<double> HistogramKde::density(const std::vector<double>& at, double h) const {
  if (!(h > 0.0) || !std::isfinite(h)) throw std::invalid_argument("HistogramKde::density: h must be > 0");
  std::vector<double> out(at.size(), 0.0);
  if (count_ <= 0.0) return out;
  constexpr double kInvSqrt2Pi = 0.39894228040143267794;
  const double norm = kInvSqrt2Pi / (h * count_);
  const double inv_h = 1.0 / h;
  // The kernel is negligible beyond 8 h (exp(-32) ~ 1e-14 relative).
  const int reach = static_cast<int>(std::ceil(8.0 * h / bin_width_)) + 1;
  const int nb = static_cast<int>(bins_.size());
  for (std::size_t i = 0; i < at.size(); ++i) {
    const double x = at[i];
    const int centre = static_cast<int>(std::floor(x / bin_width_));
    const int lo = std::max(0, centre - reach), hi = std::min(nb - 1, centre + reach);
    double sum = 0.0;
    for (int b = lo; b <= hi; ++b) {
      if (bins_[b] == 0.0) continue;
      const double c = (b + 0.5) * bin_width_;
      const double u = (x - c) * inv_h;
      sum += bins_[b] * std::exp(-0.5 * u * u);
    }
    // Reflection at 0: the mirrored samples -c lie within reach of x only for small x.
    const int mirror_hi = std::min(nb - 1, reach - centre);
    for (int b = 0; b <= mirror_hi; ++b) {
      if (bins_[b] == 0.0) continue;
      const double u = (x + (b + 0.5) * bin_width_) * inv_h;
      sum += bins_[b] * std::exp(-0.5 * u * u);
    }
    out[i] = x < 0.0 ? 0.0 : sum * norm;
  }
  return out;
}

void HistogramKde::merge(const HistogramKde& other) {
  if (other.bins_.size() != bins_.size() || other.bin_width_ != bin_width_) {
    throw std::invalid_argument("HistogramKde::merge: histograms differ in shape");
  }
  for (std::size_t b = 0; b < bins_.size(); ++b) bins_[b] += other.bins_[b];
  count_ += other.count_;
  sum_ += other.sum_;
  sum_sq_ += other.sum_sq_;
}

}  // namespace rfid_sensor_model
