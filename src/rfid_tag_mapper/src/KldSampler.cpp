#include "rfid_tag_mapper/KldSampler.h"

#include "rfid_tag_mapper/TagMapperParameters.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_set>

#include "rfid_tag_mapper/ChiSquareQuantile.h"

namespace rfid_tag_mapper {

void KldParams::validate() const {
  // The ranges are the tag mapper's table's (TagMapperParameters.cpp): written once.
  TagMapperParameters p;
  p.mapper.kld = *this;
  p.validate();
}

KldSampler::KldSampler(const KldParams& params) : params_(params) {
  params_.validate();
  inv_bin_size_ = 1.0 / params_.bin_size;
}

double KldSampler::requiredDraws(int k) {
  if (k <= 1) return 0.0;
  if (static_cast<int>(required_draws_.size()) <= k) {
    const int old = static_cast<int>(required_draws_.size());
    required_draws_.resize(std::max(k + 1, 2 * old), -1.0);
  }
  double& n = required_draws_[k];
  if (n < 0.0) n = chiSquareQuantile(k - 1, 1.0 - params_.delta) / (2.0 * params_.epsilon);
  return n;
}

std::uint64_t KldSampler::binKey(double x, double y, double z) const {
  // 21 bits per axis: +-1e6 bins, far beyond any site.
  const auto axis = [&](double v) {
    const auto i = static_cast<std::int64_t>(std::floor(v * inv_bin_size_)) + (1 << 20);
    return static_cast<std::uint64_t>(std::clamp<std::int64_t>(i, 0, (1 << 21) - 1));
  };
  return axis(x) | (axis(y) << 21) | (axis(z) << 42);
}

KldSelection KldSampler::select(const std::vector<double>& weights,
                                const std::function<std::uint64_t(int)>& bin_of, SplitMix64& rng) {
  KldSelection out;
  const int n = static_cast<int>(weights.size());
  double total = 0.0;
  std::vector<std::pair<double, int>> order;  // (E_i / w_i, i): ascending = order of drawing
  order.reserve(n);
  std::exponential_distribution<double> exponential(1.0);
  for (int i = 0; i < n; ++i) {
    if (!(weights[i] > 0.0)) continue;
    total += weights[i];
    order.emplace_back(exponential(rng) / weights[i], i);
  }
  if (order.empty()) return out;

  std::unordered_set<std::uint64_t> bins;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const int k_floor = std::min<int>(params_.k_min, static_cast<int>(order.size()));
  double selected_weight = 0.0;
  std::size_t sorted_end = 0;  // order[0, sorted_end) is sorted
  std::size_t next = 0;
  const auto take = [&]() {
    if (next == sorted_end) {
      // Sort the next chunk only: most calls need a small prefix of the order.
      const std::size_t chunk = std::max<std::size_t>(1024, 2 * sorted_end);
      const std::size_t end = std::min(order.size(), sorted_end + chunk);
      std::nth_element(order.begin() + sorted_end, order.begin() + (end - 1), order.end());
      std::sort(order.begin() + sorted_end, order.begin() + end);
      sorted_end = end;
    }
    const int i = order[next++].second;
    out.indices.push_back(i);
    selected_weight += weights[i];
    bins.insert(bin_of(i));
  };

  out.draws = 1;
  take();
  while (next < order.size()) {
    const int kept = static_cast<int>(out.indices.size());
    const double limit = kept >= params_.k_min
                             ? std::min<double>(params_.n_max, std::ceil(requiredDraws(static_cast<int>(bins.size()))))
                             : static_cast<double>(params_.n_max);
    if (out.draws >= limit) break;
    const double p_new = 1.0 - selected_weight / total;
    if (!(p_new > 1e-15)) {
      out.draws = static_cast<long long>(limit);
      break;
    }
    // Draws up to and including the next new particle: geometric on {1, 2, ...}.
    const double u = 1.0 - uniform(rng);  // (0, 1]
    const double gap = p_new >= 1.0 ? 1.0 : 1.0 + std::floor(std::log(u) / std::log1p(-p_new));
    if (static_cast<double>(out.draws) + gap - 1.0 >= limit) {
      out.draws = static_cast<long long>(limit);
      break;
    }
    out.draws += static_cast<long long>(gap);
    take();
  }
  while (static_cast<int>(out.indices.size()) < k_floor) take();
  out.bins = static_cast<int>(bins.size());
  return out;
}

}  // namespace rfid_tag_mapper
