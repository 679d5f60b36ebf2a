// Collects the residuals of phase pairs of a training run with tags at known positions and fits the
// PhaseResidualModel the mapper weighs phase pairs with (issue 16; map_tags --learn-phase-model).
#pragma once

#include <vector>

#include "rfid_tag_mapper/PhaseResidualModel.h"

namespace rfid_tag_mapper {

// Collects the residuals of training pairs and fits a PhaseResidualModel.
class PhaseResidualLearner {
 public:
  PhaseResidualLearner(std::vector<double> rss_edges, std::vector<double> baseline_edges);
  // theta: the pair's residual at the tag's true position, scaled to the 2 pi circle (any value).
  void add(double rss, double baseline, double theta);
  long long pairs() const { return total_; }
  // Bins with fewer than min_samples pairs take the value of the nearest RSS bin of their baseline row that
  // has enough (ties: the stronger one), or the row's, or all pairs' mean. Throws std::runtime_error
  // without any pair.
  PhaseResidualModel fit(long long min_samples) const;

 private:
  std::vector<double> rss_edges_, baseline_edges_;
  std::vector<double> cos_sum_;
  std::vector<long long> count_;
  double cos_total_ = 0.0;
  long long total_ = 0;
};

}  // namespace rfid_tag_mapper
