#include "rfid_tag_mapper/MapCalibration.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "rfid_tag_mapper/ChiSquareQuantile.h"

namespace rfid_tag_mapper {

double squaredMahalanobis(const Eigen::Vector3d& error, const Eigen::Matrix3d& covariance, int dims) {
  if (dims != 2 && dims != 3) throw std::invalid_argument("squaredMahalanobis: dims must be 2 or 3");
  const Eigen::MatrixXd c = 0.5 * (covariance + covariance.transpose()).topLeftCorner(dims, dims) +
                            1e-12 * Eigen::MatrixXd::Identity(dims, dims);
  const Eigen::VectorXd e = error.head(dims);
  // LDLT with pivoting copes with the semi-definite covariances of collapsed clouds.
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(c);
  return std::max(0.0, e.dot(ldlt.solve(e)));
}

MapCalibration::MapCalibration(int dims)
    : dims_(dims), q68_(chiSquareQuantile(dims, 0.68)), q95_(chiSquareQuantile(dims, 0.95)) {
  if (dims != 2 && dims != 3) throw std::invalid_argument("MapCalibration: dims must be 2 or 3");
}

void MapCalibration::add(const Eigen::Vector3d& error, const Eigen::Matrix3d& covariance) {
  const double d2 = squaredMahalanobis(error, covariance, dims_);
  ++count_;
  if (d2 <= q68_) ++inside68_;
  if (d2 <= q95_) ++inside95_;
  const double d = std::sqrt(d2);
  sum_d_ += d;
  d_.push_back(d);
}

double MapCalibration::coverage68() const {
  return count_ == 0 ? std::numeric_limits<double>::quiet_NaN() : static_cast<double>(inside68_) / count_;
}

double MapCalibration::coverage95() const {
  return count_ == 0 ? std::numeric_limits<double>::quiet_NaN() : static_cast<double>(inside95_) / count_;
}

double MapCalibration::meanNormalisedError() const {
  return count_ == 0 ? std::numeric_limits<double>::quiet_NaN() : sum_d_ / count_;
}

double MapCalibration::medianNormalisedError() const {
  if (d_.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::vector<double> s = d_;
  std::sort(s.begin(), s.end());
  const std::size_t n = s.size();
  return n % 2 == 1 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
}

double MapCalibration::calibratedMeanNormalisedError() const {
  // Mean of the chi distribution: sqrt(2) Gamma((k + 1) / 2) / Gamma(k / 2).
  return std::sqrt(2.0) * std::exp(std::lgamma(0.5 * (dims_ + 1)) - std::lgamma(0.5 * dims_));
}

}  // namespace rfid_tag_mapper
