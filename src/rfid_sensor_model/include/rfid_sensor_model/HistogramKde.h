// Gaussian kernel density estimation over a fine histogram of samples (Vorst & Zell use a Gaussian KDE with
// the normal-reference bandwidth h = 1.06 sigma n^(-1/5)). Binning first makes the cost independent of the
// number of samples (3e7 fingerprint pairs): with bins much narrower than h (0.01 m against h ~ 0.1 m and
// more) the binning error is O(bin^2 / h^2) of the density, far below the KDE's own bias.
// Samples live on [0, inf) (distances): the estimate reflects the kernel at 0 so that no mass is lost to
// negative values (without it the density at d = 0 would be about halved).
#pragma once

#include <vector>

namespace rfid_sensor_model {

class HistogramKde {
 public:
  // Histogram of bin width `bin_width` (> 0) over [0, bin_width * bins).
  HistogramKde(double bin_width, int bins);

  // Adds a sample (>= 0; samples beyond the last bin go into the last bin, negatives into the first).
  void add(double x, double weight = 1.0);
  // Exact moments of the added samples (not of the bins): used for the bandwidth.
  double count() const { return count_; }
  double mean() const;
  double stddev() const;  // population standard deviation (divisor n)
  // h = 1.06 sigma n^(-1/5); 0 if fewer than 2 samples or sigma = 0.
  double normalReferenceBandwidth() const;

  // Density at each x of `at` with bandwidth h (> 0), normalized to integrate to 1 over [0, inf).
  // All zero if no sample was added.
  std::vector<double> density(const std::vector<double>& at, double h) const;

  // Merges another histogram of the same shape (sums counts and moments).
  void merge(const HistogramKde& other);

  double binWidth() const { return bin_width_; }
  const std::vector<double>& bins() const { return bins_; }

 private:
  double bin_width_;
  std::vector<double> bins_;
  double count_ = 0.0, sum_ = 0.0, sum_sq_ = 0.0;
};

}  // namespace rfid_sensor_model
