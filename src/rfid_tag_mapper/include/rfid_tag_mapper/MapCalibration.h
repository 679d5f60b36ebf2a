// How well a tag map's covariances describe its errors: for each tag the squared Mahalanobis distance of
// the true position from the estimate, d^2 = e^T C^-1 e, in x/y (2D) and in x/y/z (3D). A calibrated map
// has d^2 distributed as chi-square with 2 (3) degrees of freedom, so the true position lies inside the
// 68 % / 95 % ellipse (d^2 <= chi2 quantile) for 68 % / 95 % of the tags, and the mean normalised error
// (mean of d) is sqrt(2) * Gamma(3/2) / Gamma(1) = 1.25 in 2D and 1.60 in 3D.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace rfid_tag_mapper {

// Squared Mahalanobis distance of `error` under `covariance` (both restricted to the first `dims` axes).
// A singular covariance (a collapsed cloud) is regularised by 1e-12 m^2 on the diagonal: a tag with zero
// covariance and any error is far outside every ellipse, and d^2 stays finite.
double squaredMahalanobis(const Eigen::Vector3d& error, const Eigen::Matrix3d& covariance, int dims);

class MapCalibration {
 public:
  // dims 2: x/y; 3: x/y/z.
  explicit MapCalibration(int dims);
  void add(const Eigen::Vector3d& error, const Eigen::Matrix3d& covariance);
  std::size_t count() const { return count_; }
  // Fraction of tags whose true position lies inside the `probability` ellipse (0.68 or 0.95 are tracked).
  double coverage68() const;
  double coverage95() const;
  double meanNormalisedError() const;  // mean of sqrt(d^2)
  double medianNormalisedError() const;
  // The mean normalised error of a calibrated map (chi distribution's mean).
  double calibratedMeanNormalisedError() const;

 private:
  int dims_;
  double q68_, q95_;
  std::size_t count_ = 0, inside68_ = 0, inside95_ = 0;
  double sum_d_ = 0.0;
  std::vector<double> d_;
};

}  // namespace rfid_tag_mapper
