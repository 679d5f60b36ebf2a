#include "rfid_sensor_model/FingerprintModelLearner.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "rfid_sensor_model/HistogramKde.h"

namespace rfid_sensor_model {

void FingerprintModelLearnerParams::validate() const {
  auto fail = [](const std::string& name, double v, const std::string& range) {
    throw std::invalid_argument("FingerprintModelLearner: " + name + " = " + std::to_string(v) + " must be " +
                                range);
  };
  if (k_max < 1 || k_max > 1000) fail("k_max", k_max, "in [1, 1000]");
  if (!(distance_step > 0.0 && distance_step <= 10.0)) fail("distance_step", distance_step, "in (0, 10]");
  if (!(max_distance >= 0.0 && max_distance <= 1e5)) fail("max_distance", max_distance, "in [0, 1e5] (0: auto)");
  if (!(histogram_bin > 0.0 && histogram_bin <= distance_step)) {
    fail("histogram_bin", histogram_bin, "in (0, distance_step]");
  }
  if (!(bandwidth >= 0.0 && bandwidth <= 1e3)) fail("bandwidth", bandwidth, "in [0, 1000] (0: normal reference)");
}

FingerprintModelLearner::FingerprintModelLearner(const FingerprintModelLearnerParams& params) : params_(params) {
  params_.validate();
}

void FingerprintModelLearner::add(Fingerprint fingerprint, const Eigen::Vector2d& position) {
  if (!position.allFinite()) throw std::invalid_argument("FingerprintModelLearner::add: position not finite");
  fingerprint.normalize();
  fingerprints_.push_back(std::move(fingerprint));
  positions_.push_back(position);
}

FingerprintModelLearning FingerprintModelLearner::learn(FingerprintModelInfo info) const {
  const std::size_t n = fingerprints_.size();
  if (n < 2) throw std::runtime_error("FingerprintModelLearner: needs at least 2 fingerprints, got " + std::to_string(n));
  Eigen::Vector2d lo = positions_.front(), hi = positions_.front();
  for (const auto& p : positions_) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double diagonal = (hi - lo).norm();
  if (!(diagonal > 0.0)) throw std::runtime_error("FingerprintModelLearner: all fingerprints share one position");

  const int k_max = params_.k_max;
  const int histogram_bins = static_cast<int>(std::ceil(diagonal / params_.histogram_bin)) + 2;
  std::vector<HistogramKde> by_k(k_max + 1, HistogramKde(params_.histogram_bin, histogram_bins));

  // Inverted index key -> earlier fingerprints containing it; shared[j] counts keys fingerprint i shares with j.
  std::unordered_map<TagAntennaKey, std::vector<std::uint32_t>> postings;
  std::vector<int> shared(n, 0);
  std::vector<std::uint32_t> touched;
  double max_pair_distance = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    touched.clear();
    for (const TagAntennaKey key : fingerprints_[i].keys) {
      auto& list = postings[key];
      for (const std::uint32_t j : list) {
        if (shared[j]++ == 0) touched.push_back(j);
      }
      list.push_back(static_cast<std::uint32_t>(i));
    }
    const Eigen::Vector2d& xi = positions_[i];
    HistogramKde& zero = by_k[0];
    for (std::size_t j = 0; j < i; ++j) {
      const double d = (xi - positions_[j]).norm();
      max_pair_distance = std::max(max_pair_distance, d);
      const int k = shared[j];
      if (k == 0) {
        zero.add(d);
      } else {
        by_k[std::min(k, k_max)].add(d);
      }
    }
    for (const std::uint32_t j : touched) shared[j] = 0;
  }

  const double total_pairs = static_cast<double>(n) * (n - 1) / 2.0;
  double all_sum = 0.0, all_sum_sq = 0.0;
  for (const auto& h : by_k) {
    all_sum += h.mean() * h.count();
    all_sum_sq += (h.stddev() * h.stddev() + h.mean() * h.mean()) * h.count();
  }
  const double all_mean = all_sum / total_pairs;
  const double all_sigma = std::sqrt(std::max(all_sum_sq / total_pairs - all_mean * all_mean, 0.0));

  const double extent = params_.max_distance > 0.0 ? params_.max_distance : max_pair_distance;
  const int columns = std::max(2, static_cast<int>(std::floor(extent / params_.distance_step + 1e-9)) + 1);
  std::vector<double> at(columns);
  for (int c = 0; c < columns; ++c) at[c] = c * params_.distance_step;

  FingerprintModelLearning out;
  out.prior.assign(k_max + 1, 0.0);
  out.pair_counts.assign(k_max + 1, 0);
  out.bandwidths.assign(k_max + 1, 0.0);
  std::vector<std::vector<double>> weighted(k_max + 1);  // p(Z = k) p(d | Z = k)
  out.evidence.assign(columns, 0.0);
  double bandwidth_sum = 0.0;
  for (int k = 0; k <= k_max; ++k) {
    const HistogramKde& h = by_k[k];
    out.pair_counts[k] = static_cast<long long>(std::llround(h.count()));
    out.prior[k] = h.count() / total_pairs;
    weighted[k].assign(columns, 0.0);
    if (h.count() <= 0.0) continue;
    double bw = params_.bandwidth;
    if (bw <= 0.0) {
      bw = h.normalReferenceBandwidth();
      // One pair, or all at one distance: borrow sigma from all pairs, keep this k's n in the rule.
      if (!(bw > 0.0)) bw = 1.06 * all_sigma * std::pow(h.count(), -0.2);
      bw = std::max(bw, params_.histogram_bin);
    }
    out.bandwidths[k] = bw;
    bandwidth_sum += bw * h.count();
    const std::vector<double> density = h.density(at, bw);
    for (int c = 0; c < columns; ++c) {
      weighted[k][c] = out.prior[k] * density[c];
      out.evidence[c] += weighted[k][c];
    }
  }
  std::vector<double> table(static_cast<std::size_t>(k_max + 1) * columns);
  for (int k = 0; k <= k_max; ++k) {
    for (int c = 0; c < columns; ++c) {
      // Where no pair distance reaches (the density underflowed), fall back to the prior.
      table[static_cast<std::size_t>(k) * columns + c] =
          out.evidence[c] > 1e-300 ? weighted[k][c] / out.evidence[c] : out.prior[k];
    }
  }
  info.pairs = static_cast<long long>(total_pairs);
  double keys = 0.0;
  for (const auto& f : fingerprints_) keys += static_cast<double>(f.keys.size());
  info.keys_per_round = keys / static_cast<double>(n);
  info.bandwidth = bandwidth_sum / total_pairs;
  out.model = FingerprintModel(k_max, params_.distance_step, columns, std::move(table), std::move(info));
  return out;
}

}  // namespace rfid_sensor_model
