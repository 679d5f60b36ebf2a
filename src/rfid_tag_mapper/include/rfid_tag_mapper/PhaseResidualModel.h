// The learned spread of phase-pair residuals (issue 16): what reader noise and multipath do to the phase
// difference of a pair of reads, by the weaker read's RSS and the pair's baseline.
//
// Why learned: multipath bends the phase. The reply that reaches the antenna is the direct path plus the
// field scattered by the room; the phase of the sum follows the direct path only while the direct part
// dominates. Far or oblique tags, whose direct power is down at the diffuse floor (RSS flat with distance:
// the calibration issue's finding on the real L-CAS recording, which the simulator reproduces), give phase
// differences that say little or nothing about 4 pi dd / lambda. A constant per-read noise (PhaseNoiseModel)
// either trusts those pairs (clouds pulled to a wrong lobe: 2 m errors on the calibrated simulator) or
// distrusts the good ones. The RSS of the weaker read is what the mapper knows of the direct share, and the
// baseline decides how much of the scattered field has decorrelated between the two reads, so the spread
// is learned per (RSS, baseline) bin from a training run with tags at known positions, as the antenna model
// is (map_tags --learn-phase-model with --world).
//
// Each bin holds the mean of cos(theta) over its training pairs, theta the residual scaled to the 2 pi circle:
// the mean resultant length about zero, so that a bias lowers it as a spread does. The mapper uses the
// wrapped normal of the same mean resultant length, sd = sqrt(-2 ln R), adds the pose error terms of
// PhaseNoiseModel and builds the pair's von Mises from the sum.
#pragma once

#include <string>
#include <vector>

namespace rfid_tag_mapper {

class PhaseResidualModel {
 public:
  // rss_edges (dBm) and baseline_edges (m): increasing bin edges (values outside the outer edges fall into
  // the outer bins); resultant: the mean resultant length of each bin, row-major by baseline
  // (resultant[b * rss_bins + r]), each in (0, 1]; samples: the training pairs of each bin (same layout);
  // overall: the mean resultant length of all pairs (reads without RSS). Throws std::invalid_argument.
  PhaseResidualModel(std::vector<double> rss_edges, std::vector<double> baseline_edges, std::vector<double> resultant,
                     std::vector<long long> samples, double overall);

  // Equivalent wrapped-normal sd (rad, on the 2 pi circle) of a pair whose weaker read has this RSS (dBm;
  // NaN: unknown) and whose antennas are `baseline` m apart.
  double sd(double rss, double baseline) const;
  double resultant(double rss, double baseline) const;

  int rssBins() const { return static_cast<int>(rss_edges_.size()) - 1; }
  int baselineBins() const { return static_cast<int>(baseline_edges_.size()) - 1; }
  const std::vector<double>& rssEdges() const { return rss_edges_; }
  const std::vector<double>& baselineEdges() const { return baseline_edges_; }
  const std::vector<double>& resultants() const { return resultant_; }
  const std::vector<long long>& samples() const { return samples_; }
  double overall() const { return overall_; }

  // YAML (key phase_residual_model); strict loading (rfid_core::YamlMap), atomic writing.
  static PhaseResidualModel load(const std::string& path);
  void save(const std::string& path, const std::string& source) const;
  // Markdown table of the bins (what the learner prints).
  std::string table() const;

  // Throws std::invalid_argument unless the edges are finite, at least 2 and increasing.
  static void checkEdges(const std::vector<double>& edges, const char* what);
  // The bin of v (values outside the outer edges: the outer bins).
  static int binOf(const std::vector<double>& edges, double v);

 private:
  std::vector<double> rss_edges_, baseline_edges_, resultant_;
  std::vector<long long> samples_;
  double overall_;
};

}  // namespace rfid_tag_mapper
