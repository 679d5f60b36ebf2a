// Summary statistics of a set of errors (m, rad, ...), the same way in every evaluator so that numbers in
// different packages' RESULTS.md compare: mean, standard deviation (n - 1), RMSE, median and percentiles by
// linear interpolation between order statistics, min/max, and the empirical CDF.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace rfid_sensor_model {

struct ErrorSummary {
  std::size_t count = 0;
  double mean = 0.0, std = 0.0, rmse = 0.0, min = 0.0, median = 0.0, p90 = 0.0, p95 = 0.0, max = 0.0;
  // "n=.. mean=.. std=.. median=.. p95=.. max=.." with `precision` decimals.
  std::string toString(int precision = 3) const;
};

class ErrorStatistics {
 public:
  ErrorStatistics() = default;
  explicit ErrorStatistics(std::vector<double> values);  // throws std::invalid_argument on non-finite

  void add(double value);  // throws std::invalid_argument on non-finite
  std::size_t count() const { return values_.size(); }
  bool empty() const { return values_.empty(); }
  const std::vector<double>& values() const { return values_; }

  // All of the following return NaN for an empty set (std for fewer than 2 values).
  double mean() const;
  double stddev() const;  // sample standard deviation, divisor n - 1
  double rmse() const;    // sqrt(mean(x^2))
  double min() const;
  double max() const;
  double median() const { return percentile(50.0); }
  // q in [0, 100]; linear interpolation between closest ranks (numpy's default). Throws on q outside.
  double percentile(double q) const;
  // Fraction of values <= x.
  double cdf(double x) const;
  // The empirical CDF as (value, fraction <= value) steps, one per distinct value, ascending.
  std::vector<std::pair<double, double>> cdfCurve() const;
  ErrorSummary summary() const;

 private:
  const std::vector<double>& sorted() const;

  std::vector<double> values_;
  mutable std::vector<double> sorted_;
  mutable bool sorted_valid_ = false;
};

}  // namespace rfid_sensor_model
