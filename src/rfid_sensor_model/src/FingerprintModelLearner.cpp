#include "rfid_sensor_model/FingerprintModelLearner.h"

#include <algorithm>
#include <cmath>
#include <memory>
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
  if (jaccard_bins < 0 || jaccard_bins > 1000) fail("jaccard_bins", jaccard_bins, "in [0, 1000] (0: none)");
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

namespace {

// Row tables p(row | d) from per-row histograms of pair distances: KDE per row (normal reference bandwidth
// unless fixed), p(row) by counting, p(d) as the mixture of the same kernels, Bayes (Eq. 5).
struct RowTables {
  std::vector<double> table, prior, bandwidths, evidence;
  std::vector<long long> counts;
  double mean_bandwidth = 0.0;
};

RowTables tabulate(const std::vector<HistogramKde>& rows, double total_pairs, const std::vector<double>& at,
                   const FingerprintModelLearnerParams& params) {
  double all_sum = 0.0, all_sum_sq = 0.0;
  for (const auto& h : rows) {
    all_sum += h.mean() * h.count();
    all_sum_sq += (h.stddev() * h.stddev() + h.mean() * h.mean()) * h.count();
  }
  const double all_mean = all_sum / total_pairs;
  const double all_sigma = std::sqrt(std::max(all_sum_sq / total_pairs - all_mean * all_mean, 0.0));
  const std::size_t n_rows = rows.size(), columns = at.size();
  RowTables out;
  out.prior.assign(n_rows, 0.0);
  out.counts.assign(n_rows, 0);
  out.bandwidths.assign(n_rows, 0.0);
  out.evidence.assign(columns, 0.0);
  std::vector<std::vector<double>> weighted(n_rows);  // p(row) p(d | row)
  double bandwidth_sum = 0.0;
  for (std::size_t k = 0; k < n_rows; ++k) {
    const HistogramKde& h = rows[k];
    out.counts[k] = static_cast<long long>(std::llround(h.count()));
    out.prior[k] = h.count() / total_pairs;
    weighted[k].assign(columns, 0.0);
    if (h.count() <= 0.0) continue;
    double bw = params.bandwidth;
    if (bw <= 0.0) {
      bw = h.normalReferenceBandwidth();
      // One pair, or all at one distance: borrow sigma from all pairs, keep this row's n in the rule.
      if (!(bw > 0.0)) bw = 1.06 * all_sigma * std::pow(h.count(), -0.2);
      bw = std::max(bw, params.histogram_bin);
    }
    out.bandwidths[k] = bw;
    bandwidth_sum += bw * h.count();
    const std::vector<double> density = h.density(at, bw);
    for (std::size_t c = 0; c < columns; ++c) {
      weighted[k][c] = out.prior[k] * density[c];
      out.evidence[c] += weighted[k][c];
    }
  }
  out.table.resize(n_rows * columns);
  for (std::size_t k = 0; k < n_rows; ++k) {
    for (std::size_t c = 0; c < columns; ++c) {
      // Where no pair distance reaches (the density underflowed), fall back to the prior.
      out.table[k * columns + c] = out.evidence[c] > 1e-300 ? weighted[k][c] / out.evidence[c] : out.prior[k];
    }
  }
  out.mean_bandwidth = bandwidth_sum / total_pairs;
  return out;
}

// Tag ids of a fingerprint (antenna dropped), sorted and unique.
std::vector<std::uint64_t> tagsOf(const Fingerprint& f) {
  std::vector<std::uint64_t> tags;
  tags.reserve(f.keys.size());
  for (const TagAntennaKey key : f.keys) tags.push_back(key >> 16);
  std::sort(tags.begin(), tags.end());
  tags.erase(std::unique(tags.begin(), tags.end()), tags.end());
  return tags;
}

}  // namespace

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
  const int jbins = params_.jaccard_bins;
  const int histogram_bins = static_cast<int>(std::ceil(diagonal / params_.histogram_bin)) + 2;
  const HistogramKde empty_histogram(params_.histogram_bin, histogram_bins);
  std::vector<HistogramKde> by_k(k_max + 1, empty_histogram);
  std::vector<HistogramKde> by_j(jbins > 0 ? jbins + 1 : 0, empty_histogram);
  std::vector<HistogramKde> by_tag_j(jbins > 0 ? jbins + 1 : 0, empty_histogram);

  // Inverted index key -> earlier fingerprints containing it; shared[j] counts keys fingerprint i shares with j
  // (tag_shared[j] likewise for tags, whichever antenna read them).
  std::unordered_map<TagAntennaKey, std::vector<std::uint32_t>> postings, tag_postings;
  std::vector<int> shared(n, 0), tag_shared(n, 0), tag_sizes(n, 0);
  std::vector<std::uint32_t> touched, tag_touched;
  double max_pair_distance = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    touched.clear();
    tag_touched.clear();
    for (const TagAntennaKey key : fingerprints_[i].keys) {
      auto& list = postings[key];
      for (const std::uint32_t j : list) {
        if (shared[j]++ == 0) touched.push_back(j);
      }
      list.push_back(static_cast<std::uint32_t>(i));
    }
    if (jbins > 0) {
      const auto tags = tagsOf(fingerprints_[i]);
      tag_sizes[i] = static_cast<int>(tags.size());
      for (const std::uint64_t tag : tags) {
        auto& list = tag_postings[tag];
        for (const std::uint32_t j : list) {
          if (tag_shared[j]++ == 0) tag_touched.push_back(j);
        }
        list.push_back(static_cast<std::uint32_t>(i));
      }
    }
    const Eigen::Vector2d& xi = positions_[i];
    const int size_i = static_cast<int>(fingerprints_[i].keys.size());
    for (std::size_t j = 0; j < i; ++j) {
      const double d = (xi - positions_[j]).norm();
      max_pair_distance = std::max(max_pair_distance, d);
      const int k = shared[j];
      by_k[std::min(k, k_max)].add(d);
      if (jbins > 0) {
        by_j[FingerprintModel::jaccardRow(k, size_i, static_cast<int>(fingerprints_[j].keys.size()), jbins)].add(d);
        by_tag_j[FingerprintModel::jaccardRow(tag_shared[j], tag_sizes[i], tag_sizes[j], jbins)].add(d);
      }
    }
    for (const std::uint32_t j : touched) shared[j] = 0;
    for (const std::uint32_t j : tag_touched) tag_shared[j] = 0;
  }

  const double total_pairs = static_cast<double>(n) * (n - 1) / 2.0;
  const double extent = params_.max_distance > 0.0 ? params_.max_distance : max_pair_distance;
  const int columns = std::max(2, static_cast<int>(std::floor(extent / params_.distance_step + 1e-9)) + 1);
  std::vector<double> at(columns);
  for (int c = 0; c < columns; ++c) at[c] = c * params_.distance_step;

  RowTables equ_tables = tabulate(by_k, total_pairs, at, params_);
  FingerprintModelLearning out;
  out.prior = equ_tables.prior;
  out.pair_counts = equ_tables.counts;
  out.bandwidths = equ_tables.bandwidths;
  out.evidence = equ_tables.evidence;
  info.pairs = static_cast<long long>(total_pairs);
  double keys = 0.0;
  for (const auto& f : fingerprints_) keys += static_cast<double>(f.keys.size());
  info.keys_per_round = keys / static_cast<double>(n);
  info.bandwidth = equ_tables.mean_bandwidth;
  out.model = FingerprintModel(k_max, params_.distance_step, columns, std::move(equ_tables.table), info);
  if (jbins > 0) {
    RowTables j = tabulate(by_j, total_pairs, at, params_), tj = tabulate(by_tag_j, total_pairs, at, params_);
    out.model.setJaccard(std::make_shared<FingerprintModel>(jbins, params_.distance_step, columns, std::move(j.table), info));
    out.model.setTagJaccard(
        std::make_shared<FingerprintModel>(jbins, params_.distance_step, columns, std::move(tj.table), info));
  }
  return out;
}

}  // namespace rfid_sensor_model
