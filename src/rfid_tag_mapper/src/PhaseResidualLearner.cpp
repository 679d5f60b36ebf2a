#include "rfid_tag_mapper/PhaseResidualLearner.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rfid_tag_mapper {

namespace {
// A bin whose training pairs point nowhere (mean cos <= 0) is as good as uniform: a small positive
// resultant keeps the sd finite (sqrt(-2 ln 0.01) = 3.03 rad: kappa ~ 0.02).
constexpr double kSmallestResultant = 0.01;
}  // namespace

PhaseResidualLearner::PhaseResidualLearner(std::vector<double> rss_edges, std::vector<double> baseline_edges)
    : rss_edges_(std::move(rss_edges)), baseline_edges_(std::move(baseline_edges)) {
  PhaseResidualModel::checkEdges(rss_edges_, "rss_edges");
  PhaseResidualModel::checkEdges(baseline_edges_, "baseline_edges");
  const std::size_t cells = (rss_edges_.size() - 1) * (baseline_edges_.size() - 1);
  cos_sum_.assign(cells, 0.0);
  count_.assign(cells, 0);
}

void PhaseResidualLearner::add(double rss, double baseline, double theta) {
  if (!std::isfinite(theta)) return;
  const double c = std::cos(theta);
  cos_total_ += c;
  ++total_;
  if (!std::isfinite(rss) || !std::isfinite(baseline)) return;
  const int nr = static_cast<int>(rss_edges_.size()) - 1;
  const std::size_t i = static_cast<std::size_t>(PhaseResidualModel::binOf(baseline_edges_, baseline)) * nr +
                        PhaseResidualModel::binOf(rss_edges_, rss);
  cos_sum_[i] += c;
  ++count_[i];
}

PhaseResidualModel PhaseResidualLearner::fit(long long min_samples) const {
  if (total_ == 0) throw std::runtime_error("PhaseResidualLearner: no phase pair to learn from");
  const auto clampR = [](double r) { return std::clamp(r, kSmallestResultant, 1.0); };
  const double overall = clampR(cos_total_ / total_);
  const int nr = static_cast<int>(rss_edges_.size()) - 1, nb = static_cast<int>(baseline_edges_.size()) - 1;
  std::vector<double> r(cos_sum_.size(), overall);
  for (int b = 0; b < nb; ++b) {
    double row_sum = 0.0;
    long long row_n = 0;
    for (int k = 0; k < nr; ++k) {
      row_sum += cos_sum_[b * nr + k];
      row_n += count_[b * nr + k];
    }
    const double row = row_n >= min_samples && row_n > 0 ? clampR(row_sum / row_n) : overall;
    for (int k = 0; k < nr; ++k) {
      // Nearest RSS bin of the row with enough pairs; at equal distance the stronger (higher RSS) one.
      int best = -1;
      for (int d = 0; d < nr && best < 0; ++d) {
        for (int j : {k + d, k - d}) {
          if (j >= 0 && j < nr && count_[b * nr + j] >= min_samples && count_[b * nr + j] > 0) {
            best = j;
            break;
          }
        }
      }
      r[b * nr + k] = best < 0 ? row : clampR(cos_sum_[b * nr + best] / count_[b * nr + best]);
    }
  }
  return PhaseResidualModel(rss_edges_, baseline_edges_, std::move(r), count_, overall);
}

}  // namespace rfid_tag_mapper
