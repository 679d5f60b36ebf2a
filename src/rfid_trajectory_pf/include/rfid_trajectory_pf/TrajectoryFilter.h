// The trajectory particle filter of Vorst & Zell (Sects. IV–V): every particle is a whole trajectory
// X_0:t (a leaf of the shared AncestryTree). One step per inventory round: prediction with the odometry
// increment since the previous round, then — if the round's fingerprint has similarity candidates among
// the earlier fingerprints — the correction w ∝ w · ∏_(k,j) p(Z = k | ‖x_j − x_t‖) with the learned
// fingerprint model, and resampling (systematic) only when N_eff = 1 / Σ w² falls below a threshold.
#pragma once

#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "rfid_sensor_model/Fingerprint.h"
#include "rfid_sensor_model/FingerprintModel.h"
#include "rfid_trajectory_pf/AncestryTree.h"
#include "rfid_trajectory_pf/FingerprintIndex.h"
#include "rfid_trajectory_pf/OdometryMotionModel.h"
#include "rfid_core/Pose2.h"

namespace rfid_trajectory_pf {

using rfid_core::Pose2;
using rfid_core::wrapAngle;

// Which similarity of two fingerprints the correction uses, and so which table of the model.
enum class Similarity {
  kEqu,         // shared tag/antenna pairs, p(Z = k | d) (the paper)
  kJaccard,     // shared / (n_i + n_j - shared) over tag/antenna pairs: less dependent on the tags per round
  kTagJaccard,  // the same over tags, whichever antenna read them: also revisits at any heading
};
// "equ", "jaccard", "tag_jaccard"; throws std::invalid_argument naming `similarity` and the allowed values.
Similarity parseSimilarity(const std::string& name);
std::string similarityName(Similarity s);

// Where an antenna looks from the robot (base frame). The heading cue maps the antennas onto each other.
struct AntennaMount {
  double yaw = 0.0;  // rad, the boresight's heading in the base frame
  double z = 0.0;    // m, height: of two antennas looking the same way, the one at the same height is taken
  // From the antenna frame's pose in the base frame (tf base → antenna): the heading of its x axis, which
  // is the boresight in this project's antenna frames (and REP 103's convention for sensors).
  static AntennaMount fromTransform(const Eigen::Isometry3d& base_from_antenna) {
    const Eigen::Matrix3d r = base_from_antenna.linear();
    return {std::atan2(r(1, 0), r(0, 0)), base_from_antenna.translation().z()};
  }
};

struct TrajectoryFilterParams {
  int particles = 1000;               // N
  // Minimal shared keys of a similarity candidate (paper: 5 tag/antenna pairs). Default 5, re-chosen in
  // session 8 on the calibrated simulator's tuning loops (office, simulator seed 3; doc/RESULTS.md,
  // "Re-tuned on the calibrated simulator"); 8 with tag_jaccard had been chosen on the uncalibrated one.
  int e_min = 5;
  int s_max = 1;                      // candidates used per correction (paper: 1)
  double resample_threshold = 0.05;   // resample when N_eff < threshold · N (paper: 5 %)
  // Fingerprints younger than this (s) are no candidates: the previous rounds, taken a few centimetres
  // away, always share the most tags and would take the s_max slots without telling anything about drift.
  // Default 60 s (held-out office runs): revisits 10–60 s old are the last few metres of the path, whose
  // length odometry already knows; with a model learned elsewhere they bend it more than they correct it.
  double candidate_min_age = 60.0;
  double oblivion_age = 0.0;          // s; > 0 forgets fingerprints older than this (paper's suggestion)
  // rad, (0, π/2]: a similarity candidate is used only if the particles' weighted mean heading change
  // since it was taken lies within this of 0 or of ±π. The antenna-wise EQU depends on heading, the model
  // p(Z = k | d) does not: a model learned where revisits are along or against the earlier direction (a
  // corridor) reads the few tag/antenna pairs shared when the robot crosses a place sideways as "2–3 m
  // apart". Default π/2 = every candidate (the paper): on the tuning run π/4 is no better (doc/RESULTS.md,
  // "Accuracy investigation"), and it skips good candidates when the filter's heading is poor.
  double candidate_axis_tolerance = M_PI / 2;
  // The paper's EQU, re-chosen with e_min on the calibrated tuning loops (72 settings: EQU with the learned
  // motion noise, the ESS guard and the smoothed estimate was best against both targets; tag_jaccard, the
  // uncalibrated simulator's choice, 0.44x odometry at best against 0.39x).
  Similarity similarity = Similarity::kEqu;
  // Guard against a correction that does not fit (a model learned elsewhere, a wrong revisit): each
  // correction's likelihood is tempered, L^α with the largest α in (0, 1] for which N_eff after the
  // correction stays >= min_ess_ratio · N_eff before. Consistent evidence still accumulates over the
  // rounds of a revisit; one round cannot throw away more than (1 - min_ess_ratio) of the particles.
  // 0 = off (the paper's Bayes update); [0, 1). Default 0.5: held-out office runs.
  double min_ess_ratio = 0.5;
  // Guard against a model that does not fit the place (a small room where every tag is seen from
  // everywhere, a tag density unlike the training site's): a candidate is skipped when its likelihood
  // averaged over the particles, Σ w_i p(s | d_i), is below min_evidence_ratio × the largest p(s | d) of its
  // similarity s at any distance, i.e. when no particle is near where the model puts that similarity. A
  // revisit after drift still counts (some particles are where the model says); a model that contradicts
  // what all particles agree on (recent odometry) is not followed. 0 = off (the paper); [0, 1). Off by
  // default: on the held-out office runs 0.1 changed nothing and 0.3 / 0.5 cost most closures.
  double min_evidence_ratio = 0.0;
  // Revisits at another heading (Vorst's single-lap loops come back at 90° to their start): which antenna
  // sees a shared tag tells the relative heading. With the antennas' mounts known (setAntennaMount), the
  // filter also searches the earlier fingerprints with the round's keys moved to the antenna that looked
  // the same way before, for every relative heading Δ between two antennas' yaws (±90° for Vorst's pairs at
  // ±45°). Such a candidate's shared pairs count as EQU (the same tags, seen looking the same way), and
  // each particle's heading change since it is weighed with ε + (1 − ε)·exp(κ(cos(Δθ − Δ) − 1)),
  // κ = 1/heading_cue_sigma², ε = 0.05: the robust von Mises of an antenna beam as wide as sigma.
  // Default on, sigma 1.5 rad: chosen in session 9 on the tuning loops (office, simulator seed 3, 13 loops ×
  // 10 seeds) by session 8's rule (residual ratio / 0.5 + final ratio / 0.3, no loop > 5 % worse):
  // 1.209 against 1.244 off; sigma 0.7 / 1.0 / 3.0 gave 1.220 / 1.214 / 1.218, so the gain is the
  // revisits found, not the width of the heading term (doc/RESULTS.md, "Heading cue"). Without the
  // antennas' tf, or with similarity tag_jaccard (no antenna in its keys), nothing changes.
  bool heading_cue = true;
  double heading_cue_sigma = 1.5;       // rad, (0, π]
  double heading_cue_tolerance = 0.35;  // rad, (0, π/2): how far apart two yaws may be and still match
  std::uint64_t seed = 1;
  OdometryMotionParams motion;
  void addParameters(rfid_core::ParameterTable& table);
  // Throws std::invalid_argument naming the parameter and its allowed range.
  void validate() const;
};

struct StampedPose2D {
  double stamp = 0.0;
  Pose2 pose;
};

struct StepReport {
  double stamp = 0.0;
  int candidates = 0;            // similarity candidates used in the correction
  int best_equ = 0;              // EQU of the best candidate (0 if none)
  double best_candidate_stamp = 0.0;  // when the best candidate's fingerprint was taken
  int candidates_skipped_turn = 0;  // candidates skipped by candidate_axis_tolerance
  int candidates_skipped_misfit = 0;  // candidates skipped by min_evidence_ratio
  int candidates_rotated = 0;    // candidates used that the heading cue found at a relative heading Δ ≠ 0
  double exponent = 1.0;         // α the guard (min_ess_ratio) applied to this correction
  bool corrected = false;
  bool resampled = false;
  double effective_sample_size = 0.0;
  double correction_seconds = 0.0;  // candidate search + reweighting + resampling (thread CPU time)
};

class TrajectoryFilter {
 public:
  TrajectoryFilter(std::shared_ptr<const rfid_sensor_model::FingerprintModel> model,
                   const TrajectoryFilterParams& params);

  // Starts over: every particle at `initial` (the paper: x_0 = 0) at time `stamp`.
  void reset(const Pose2& initial, double stamp);
  // One step at time `stamp` (must be later than the previous one; earlier steps throw): prediction with
  // `odometry_increment` (robot frame), then correction with `fingerprint` if it is non-null and not
  // empty. The fingerprint must be normalized.
  StepReport step(double stamp, const Pose2& odometry_increment,
                  const rfid_sensor_model::Fingerprint* fingerprint);

  int particleCount() const { return static_cast<int>(leaves_.size()); }
  std::uint32_t stepCount() const { return static_cast<std::uint32_t>(stamps_.size()); }
  double lastStamp() const { return stamps_.back(); }
  const std::vector<double>& weights() const { return weights_; }
  double effectiveSampleSize() const;
  // Index of the most likely particle (largest weight; after resampling, a copy of the previous best).
  int bestParticle() const { return best_; }
  Pose2 particlePose(int i) const { return tree_.pose(leaves_[i]); }
  std::vector<StampedPose2D> particleTrajectory(int i) const;
  std::vector<StampedPose2D> bestTrajectory() const { return particleTrajectory(best_); }
  // The smoothed trajectory, one pose per step: each step's increment (robot frame) averaged over the
  // particles' whole trajectories with their current weights, composed from x_0. A late loop closure moves
  // it all the way back (the weights are today's), and, unlike the mean of the poses, it does not shrink
  // a path whose particles differ in heading (a mean of rotated copies is shorter than each), so without
  // corrections it is the odometry itself. Cost: the distinct tree nodes alive.
  std::vector<StampedPose2D> smoothedTrajectory() const;
  // Weighted mean pose (circular mean of heading) and the 3×3 covariance of (x, y, θ), row-major.
  void meanAndCovariance(Pose2& mean, double covariance[9]) const;

  const AncestryTree& tree() const { return tree_; }
  const FingerprintIndex& index() const { return index_; }
  const TrajectoryFilterParams& params() const { return params_; }
  // The mount of antenna `antenna` (the antenna id of the fingerprints' keys); the heading cue uses every
  // antenna whose mount is set. Kept over reset().
  void setAntennaMount(int antenna, const AntennaMount& mount);
  // The relative headings Δ the heading cue tries (wrapped, not 0), from the mounts set so far.
  const std::vector<double>& headingCueTurns() const { return cue_turns_; }
  std::size_t resamplings() const { return resamplings_; }
  std::size_t corrections() const { return corrections_; }

 private:
  void correct(const rfid_sensor_model::Fingerprint& fingerprint, StepReport& report);
  void dropTurnedCandidates(StepReport& report);
  int row(const SimilarityCandidate& c, int query_size) const;  // the table row of a candidate
  double likelihood(const SimilarityCandidate& c, int query_size, double d) const;
  // Tempering exponent for min_ess_ratio (log_likelihoods_ per particle, weights_ before the correction).
  // sum1, sum_sq1: Σ w·L and Σ (w·L)² at α = 1 (L scaled by its largest value), already computed.
  double guardExponent(double sum1, double sum_sq1) const;
  void resample();
  void updateBest();
  void rebuildHeadingCue();
  // The heading cue's candidates: query's keys moved by each cue turn, merged into candidates_.
  void findRotatedCandidates(const rfid_sensor_model::Fingerprint& query, std::uint32_t end_id);

  std::shared_ptr<const rfid_sensor_model::FingerprintModel> model_;
  const rfid_sensor_model::FingerprintModel* table_ = nullptr;  // the table of params_.similarity
  TrajectoryFilterParams params_;
  OdometryMotionModel motion_;
  std::mt19937_64 rng_;
  AncestryTree tree_;
  FingerprintIndex index_;
  std::vector<AncestryTree::NodeId> leaves_;
  std::vector<double> weights_;      // normalized
  std::vector<double> scratch_weights_;  // scratch: the unnormalized new weights (log weights on underflow)
  std::vector<double> log_likelihoods_;  // scratch: this correction's log-likelihood per particle
  std::vector<double> candidate_likelihoods_;  // scratch: one candidate's likelihood per particle
  std::vector<double> row_max_;  // largest value of each row of table_ (min_evidence_ratio)
  rfid_sensor_model::Fingerprint query_;  // scratch: the fingerprint in the key space of the similarity
  std::vector<double> stamps_;       // per step (depth)
  std::vector<AncestryTree::NodeId> ancestors_, resampled_;
  std::vector<SimilarityCandidate> candidates_;
  // Per candidate: the relative heading Δ of its antenna mapping (0 = the keys as read) and the size of
  // the query it was found with.
  std::vector<double> candidate_turns_;
  std::vector<int> candidate_query_sizes_;
  std::vector<AntennaMount> mounts_;
  std::vector<bool> mount_known_;
  std::vector<double> cue_turns_;
  std::vector<std::vector<int>> cue_maps_;  // per cue turn: antenna id → the antenna it maps to, or -1
  rfid_sensor_model::Fingerprint rotated_query_;
  std::vector<SimilarityCandidate> rotated_candidates_, merged_candidates_;  // scratch of findRotatedCandidates
  std::vector<std::size_t> merge_order_;
  std::vector<double> merged_turns_;
  std::vector<int> merged_query_sizes_;
  std::vector<int> sources_;
  int best_ = 0;
  std::size_t resamplings_ = 0, corrections_ = 0;
};

}  // namespace rfid_trajectory_pf
