// The particle filter of one tag (Liu et al. Sect. III): static tag, no motion update, no resampling; every
// detection multiplies the weights by p(m | delta) with delta the particle in the detecting antenna's frame,
// every non-detection of the same round by p(m- | delta) (Sect. VI); KLD-sampling thins the set (Sect. V).
//
// Particles are stored as structure of arrays: positions as int16 offsets from a per-filter origin (1 mm
// steps for ranges up to 32 m) and log-weights as float, 8 bytes per particle in 2D and 10 in 3D. Log-weights
// are shifted so that the largest stays near 0: thousands of updates never underflow to an all-zero cloud.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include <rfid_sensor_model/AntennaModel.h>

#include "rfid_tag_mapper/CellLikelihoodTable.h"
#include "rfid_tag_mapper/KldSampler.h"
#include "rfid_tag_mapper/PhaseLikelihood.h"
#include "rfid_tag_mapper/PhaseResidualModel.h"
#include "rfid_tag_mapper/SplitMix64.h"

namespace rfid_tag_mapper {

enum class FilterDims { k2D, k3D };

struct TagFilterParams {
  FilterDims dims = FilterDims::k3D;
  int particles = 13000;        // particles of a new filter
  double z_min = 0.0;           // m, map frame: height range of a new 3D filter
  double z_max = 3.0;
  int z_levels = 0;             // 0: z uniform in [z_min, z_max]; n > 1: n equally spaced heights (Table I)
  double fixed_height = 1.0;    // m, z of every particle in 2D
  double init_range = 0.0;      // m, x/y radius of a new filter around the antenna; 0: the model's maxRange
  int collapse_detections = 3;  // consecutive detections that contradict every particle before a re-init
  bool collapse_enabled = true;  // the collapse test at all (TagMapper: off in the phase modes)
  // Compact Gaussians for converged tags (off: the paper's filter). On by default, as the node always ran:
  // memory then grows with the uncertain tags only.
  bool compact_enabled = true;
  double converge_std = 0.15;       // m, largest standard deviation of a converged tag
  int converge_min_detections = 30;
  double disagree_p_detect = 0.05;  // a detection where p(d | mean) is below this disagrees with the Gaussian
  int expand_after = 2;             // consecutive disagreeing detections that re-expand the tag
  int expand_particles = 3000;
  double expand_inflation = 3.0;    // standard deviations of the re-expanded cloud, times the Gaussian's
  // m, per axis (x, y, z; z unused in 2D), >= 0: standard deviation added in quadrature to the cloud's
  // spread in the published covariance, i.e. the covariance of the cloud's kernel density estimate with
  // a kernel at the antenna model's resolution (a cell of edge c is uniform: c / sqrt(12)). Below it the
  // model cannot tell positions apart, however many reads agree. 0: the cloud's own covariance (the paper).
  Eigen::Vector3d spread_floor = Eigen::Vector3d::Zero();
  // Moved tags: a tag with at least moved_min_detections detections and a spread (largest sd) of at most
  // moved_max_std is flagged moved and re-mapped from scratch around the detecting antenna when rounds in
  // which none of its detections fits (p(d | estimate) < moved_p_detect) add up to moved_after observations
  // in a row (the detections' weights: reads in the paper's update, stretches of travel in the decorrelated
  // one). A mapped tag whose every particle contradicts collapse_detections detections is flagged too. 0: off.
  double moved_after = 3.0;
  double moved_p_detect = 0.01;
  int moved_min_detections = 30;
  double moved_max_std = 1.0;
  // Observation (issue 16). rss_likelihood false: detections (and non-detections) only place a new cloud and
  // count, their model's likelihood is not applied (observation: phase).
  bool rss_likelihood = true;
  PhaseNoiseModel phase_noise;            // kappa of each phase pair (PhaseLikelihood.h)
  // Learned reader noise + multipath by RSS and baseline (phase/model_file); null: phase_noise.phase_sd for
  // every pair. The pose terms of phase_noise are added either way.
  std::shared_ptr<const PhaseResidualModel> phase_residual;
  double phase_outlier_probability = 0.05;  // [0, 1): the uniform share of the phase mixture
  // Regularised resampling after phase pairs (their likelihood is sharp: lambda / 2 fringes): when the
  // effective sample size falls below resample_ess * N the cloud is resampled (systematic) and every copy
  // jittered by N(0, (roughening * sd_axis * N^(-1/d))^2) per axis (Gordon, Salmond & Smith 1993's
  // roughening, at the cloud's own spread), at least 1 mm.
  // rss+phase: phase pairs are applied only once the cloud's largest sd per axis is at most this (m; the
  // antenna model gives the coarse position first); 0: always. Not used with phase alone.
  double phase_gate_sd = 0.0;
  double resample_ess = 0.5;  // [0, 1]; 0: never
  double roughening = 3.0;    // [0, 10] (3: chosen on held-out bags, doc/PHASE.md; 6 before the phase model)
  // The same regularised resampling for the antenna model's updates (issue 15). Why: the paper's static
  // cloud is never resampled, and with hundreds of (decorrelated) reads its weights degenerate onto the one
  // initial particle nearest the likelihood's peak (effective sample size ~1 on the calibrated simulator):
  // the estimate stays at the initial sampling's spacing (~0.3 m at 13000 particles over the model's range)
  // and the cloud's own covariance is millimetres. Resampled with jitter while it is still wide, the cloud
  // follows the peak down to its own width. The test runs once per observation's worth of evidence (the
  // detections' and non-detections' weights add up to 1 since the last test), not every round: a recording
  // with every read and one thinned to a read per round then test at the same moments and draw the same
  // random numbers, so the map stays independent of the read rate. 0: never (the paper; TagMapper sets 0 for
  // update: paper, whose weights are 1 per read).
  // 0.5 and 4: chosen with the spread floor on held-out simulator bags (doc/CALIBRATION.md).
  double rss_resample_ess = 0.5;  // [0, 1]
  double rss_roughening = 4.0;    // [0, 10]
  // Dormant tags (issue 20, memory at store scale): a cloud not detected for dormant_after s of stamp time
  // (0 = never) is thinned to dormant_particles by regularised resampling that keeps its mean and
  // covariance, and drawn back up to expand_particles the same way at its next detection.
  double dormant_after = 0.0;
  int dormant_particles = 256;
  void validate() const;            // throws std::invalid_argument naming the parameter and its range
};

// weight: the log-likelihood is multiplied by it (1: one independent observation, the paper; the
// decorrelated update gives the reads of one stretch of travel a total weight of 1).
struct DetectionInput {
  const CellLikelihoodTable* table = nullptr;
  Eigen::Isometry3d antenna_in_map = Eigen::Isometry3d::Identity();
  double rssi = 0.0;  // dBm, NaN: detection rate only
  float weight = 1.0f;
};

struct MissInput {
  const CellLikelihoodTable* table = nullptr;
  Eigen::Isometry3d antenna_in_map = Eigen::Isometry3d::Identity();
  float weight = 1.0f;
};

struct TagRoundReport {
  bool initialized = false;    // the filter was created from this round
  bool reinitialized = false;  // the cloud collapsed (every particle contradicted) and was re-initialised
  bool expanded = false;       // a compact Gaussian was re-expanded into particles
  bool compacted = false;      // the filter converged and was replaced by a Gaussian
  bool moved = false;          // the reads stopped fitting the estimate: flagged moved and re-initialised
  int detections = 0;
  int misses = 0;
  int phase_pairs = 0;
  bool resampled = false;      // regularised resampling after the phase pairs
  bool woken = false;          // a dormant cloud was drawn back up to expand_particles
};

class TagFilter {
 public:
  // Validates `params` (std::invalid_argument naming the parameter).
  TagFilter(const TagFilterParams& params, std::uint64_t seed);
  // Parameters shared by many filters, validated once by their owner (TagMapper): not again per tag, where
  // building the parameter table would cost more than the filter.
  TagFilter(std::shared_ptr<const TagFilterParams> params, std::uint64_t seed);

  // One inventory round for this tag: its detections (at least one), then the non-detections of the
  // round's other antennas, then KLD-sampling when `kld` is given and enabled.
  // Phase pairs of the round's reads are applied after the detections and non-detections.
  TagRoundReport processRound(const std::vector<DetectionInput>& detections,
                              const std::vector<MissInput>& misses, KldSampler* kld,
                              const std::vector<PhasePairInput>& phase_pairs = {});
  // Multiplies each weight by exp(weight * log p(pair | particle)) (kappa from params().phase_noise with
  // `range` m from the antenna to the tag); returns the largest log-weight.
  float applyPhasePair(const PhasePairInput& pair, double range);
  // Regularised resampling when the effective sample size is below ess_share * N (the phase pairs':
  // resample_ess, roughening); true if it resampled.
  bool resampleIfDepleted();
  bool resampleIfDepleted(double ess_share, double roughening);
  double effectiveSampleSize() const;
  // The same from the float log-weights with a polynomial exp (relative error < 1e-4 per weight): a pre-test
  // cheap enough for every resampling test (the exact one costs a double exp per particle).
  double approximateEffectiveSampleSize() const;
  // Thins the cloud to dormant_particles (false when it is compact or not larger). The next round with a
  // detection wakes it (TagRoundReport::woken).
  bool makeDormant();
  bool dormant() const { return dormant_; }

  // Particles uniform in the disc of radius `range` around the antenna (x/y) and [z_min, z_max] (3D).
  void initializeUniform(const Eigen::Vector3d& antenna_position, double range);
  // Equal-weight particles drawn from N(mean, cov) (x/y only in 2D).
  void initializeGaussian(const Eigen::Vector3d& mean, const Eigen::Matrix3d& cov, int particles);
  // Explicit particles (tests, tools); weights are relative, > 0.
  void setParticles(const std::vector<Eigen::Vector3d>& positions, const std::vector<double>& weights);
  // Drops the particles and keeps N(mean, cov) (converged tags); cov is the cloud's own covariance.
  void makeCompact(const Eigen::Vector3d& mean, const Eigen::Matrix3d& cov);
  // The same from a published covariance (a map file): the spread floor is taken off before it is kept, so
  // that saving and loading does not add it twice.
  void restoreCompact(const Eigen::Vector3d& mean, const Eigen::Matrix3d& published);
  void setDetections(long long n) { detections_ = n; }

  // Multiplies each weight by exp(weight * log_lik[cell + 1]) of the particle's cell in the antenna frame;
  // returns the largest log-likelihood (unweighted) over the particles.
  float applyLogLikelihood(const rfid_sensor_model::AntennaModel& model,
                           const Eigen::Isometry3d& antenna_in_map, const float* log_lik, float weight = 1.0f);
  // KLD-sampling: keeps the selected particles with their weights.
  KldSelection reduce(KldSampler& kld);
  void keep(const std::vector<int>& indices);

  bool initialized() const { return initialized_; }
  bool compact() const { return compact_; }
  int size() const { return static_cast<int>(log_weights_.size()); }
  long long detections() const { return detections_; }
  bool moved() const { return moves_ > 0; }  // flagged moved at least once (stays set; moves() counts)
  int moves() const { return moves_; }
  void setMoves(int moves) { moves_ = moves; }
  Eigen::Vector3d position(int i) const;
  std::vector<double> weights() const;  // normalised to sum 1
  const Eigen::Vector3d& mean() const;
  // The published covariance: the cloud's (or the compact Gaussian's) own plus spread_floor^2 per axis.
  Eigen::Matrix3d covariance() const;  // computed (not stored: 72 bytes per tag)
  const Eigen::Matrix3d& cloudCovariance() const;  // without the spread floor
  // One plain pass over the particle arrays (every coordinate and log-weight read, the weights summed): the
  // memory-bound floor of any update, the reference the benchmarks compare an update's cost with.
  float plainPass() const;
  // Heap and object bytes this filter holds.
  std::size_t memoryBytes() const;
  const TagFilterParams& params() const { return *params_; }

 private:
  void setOrigin(const Eigen::Vector3d& origin, double extent);
  std::int16_t quantize(double offset) const;
  void updateEstimate() const;
  void clearParticles();
  // Draws `n` equally weighted particles from the weighted cloud: systematic resampling, then each copy
  // shrunk towards the mean and jittered with the cloud's covariance (kernel shrinkage, Liu & West 2001:
  // the mean and covariance stay those of the cloud), with the kernel bandwidth of `kernel_of` samples.
  void resampleRegularised(int n, int kernel_of);
  // [z_min, z_max] in int16 steps from the origin (both resamplings keep heights inside it).
  std::pair<double, double> heightSteps() const;

  // Shared by the filters of a mapper (a copy per tag would cost ~180 bytes per tag: 2000 tags x 1000
  // particles have to fit 16 MB).
  std::shared_ptr<const TagFilterParams> params_;
  SplitMix64 rng_;
  bool initialized_ = false;
  bool compact_ = false;
  bool dormant_ = false;
  // Antenna-model weights applied since the last resampling test (a float in the bools' padding: the
  // filter does not grow, 2000 tags x 1000 particles stay under 16 MiB).
  float evidence_since_test_ = 0.0f;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  double scale_ = 1e-3;  // m per int16 step
  std::vector<std::int16_t> qx_, qy_, qz_;  // qz_ empty in 2D
  std::vector<float> log_weights_;
  float max_log_weight_ = 0.0f;
  long long detections_ = 0;
  int contradiction_streak_ = 0;
  int disagreement_streak_ = 0;
  double moved_streak_ = 0.0;
  int moves_ = 0;
  // The estimate the moved check compares detections with, refreshed every kMovedRefreshDetections
  // detections (a fresh mean costs an exp per particle; a few rounds old is as good for this test).
  bool moved_reference_valid_ = false;
  long long moved_reference_at_ = 0;
  Eigen::Vector3d moved_reference_ = Eigen::Vector3d::Zero();
  double moved_reference_sd_ = 0.0;
  bool checkMoved(const std::vector<DetectionInput>& detections);
  // The cloud's mean as of the last phase round (the range in each pair's kappa): computed from the weights
  // the effective sample size needs anyway, so a round costs one exp per particle, not two.
  bool phase_reference_valid_ = false;
  Eigen::Vector3d phase_reference_ = Eigen::Vector3d::Zero();
  mutable bool estimate_valid_ = false;
  mutable Eigen::Vector3d mean_ = Eigen::Vector3d::Zero();
  mutable Eigen::Matrix3d covariance_ = Eigen::Matrix3d::Zero();  // the cloud's own
};

}  // namespace rfid_tag_mapper
