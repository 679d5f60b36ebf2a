#include "rfid_sensor_model/ErrorStatistics.h"

#include "rfid_core/Quantile.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace rfid_sensor_model {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

std::string ErrorSummary::toString(int precision) const {
  char buffer[512];
  std::snprintf(buffer, sizeof(buffer), "n=%zu mean=%.*f std=%.*f median=%.*f p90=%.*f p95=%.*f max=%.*f", count,
                precision, mean, precision, std, precision, median, precision, p90, precision, p95, precision,
                max);
  return buffer;
}

ErrorStatistics::ErrorStatistics(std::vector<double> values) : values_(std::move(values)) {
  for (std::size_t i = 0; i < values_.size(); ++i) {
    if (!std::isfinite(values_[i])) {
      throw std::invalid_argument("ErrorStatistics: value " + std::to_string(i) + " is not finite");
    }
  }
}

void ErrorStatistics::add(double value) {
  if (!std::isfinite(value)) throw std::invalid_argument("ErrorStatistics: value is not finite");
  values_.push_back(value);
  sorted_valid_ = false;
}

const std::vector<double>& ErrorStatistics::sorted() const {
  if (!sorted_valid_) {
    sorted_ = values_;
    std::sort(sorted_.begin(), sorted_.end());
    sorted_valid_ = true;
  }
  return sorted_;
}

double ErrorStatistics::mean() const {
  if (values_.empty()) return kNaN;
  return std::accumulate(values_.begin(), values_.end(), 0.0) / values_.size();
}

double ErrorStatistics::stddev() const {
  if (values_.size() < 2) return kNaN;
  const double m = mean();
  double sum = 0.0;
  for (double v : values_) sum += (v - m) * (v - m);
  return std::sqrt(sum / (values_.size() - 1));
}

double ErrorStatistics::rmse() const {
  if (values_.empty()) return kNaN;
  double sum = 0.0;
  for (double v : values_) sum += v * v;
  return std::sqrt(sum / values_.size());
}

double ErrorStatistics::min() const { return values_.empty() ? kNaN : sorted().front(); }
double ErrorStatistics::max() const { return values_.empty() ? kNaN : sorted().back(); }

double ErrorStatistics::percentile(double q) const {
  if (!(q >= 0.0 && q <= 100.0)) {
    throw std::invalid_argument("ErrorStatistics::percentile: q must be in [0, 100], got " + std::to_string(q));
  }
  if (values_.empty()) return kNaN;
  return rfid_core::quantileOfSorted(sorted(), q / 100.0);
}

double ErrorStatistics::cdf(double x) const {
  if (values_.empty()) return kNaN;
  const auto& s = sorted();
  return static_cast<double>(std::upper_bound(s.begin(), s.end(), x) - s.begin()) / s.size();
}

std::vector<std::pair<double, double>> ErrorStatistics::cdfCurve() const {
  std::vector<std::pair<double, double>> curve;
  const auto& s = sorted();
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i + 1 < s.size() && s[i + 1] == s[i]) continue;
    curve.emplace_back(s[i], static_cast<double>(i + 1) / s.size());
  }
  return curve;
}

ErrorSummary ErrorStatistics::summary() const {
  ErrorSummary r;
  r.count = count();
  r.mean = mean();
  r.std = stddev();
  r.rmse = rmse();
  r.min = min();
  r.max = max();
  r.median = values_.empty() ? kNaN : percentile(50.0);
  r.p90 = values_.empty() ? kNaN : percentile(90.0);
  r.p95 = values_.empty() ? kNaN : percentile(95.0);
  return r;
}

}  // namespace rfid_sensor_model
