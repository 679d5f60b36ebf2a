// Monte Carlo particle filter (Heß & Röhrig, Algorithm 1), the benchmark of the paper: every particle is
// moved with its own draw of the Mecanum motion noise; a detection weights it by the probability that its
// antenna covers the detected tag (smooth across the border of 𝒜, so that particles just outside are not
// killed outright); a poll without a tag weights it by the probability of seeing none of the tags under
// its antenna. Resampling (systematic) when the effective sample size falls below a threshold.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "rfid_core/ParameterTable.h"
#include "rfid_floor_localizer/FloorEstimator.h"
#include "rfid_floor_localizer/FloorMap.h"
#include "rfid_floor_localizer/FloorMeasurementModel.h"
#include "rfid_floor_localizer/MecanumMotionModel.h"

namespace rfid_floor_localizer {

struct McpfParams {
  int particles = 1000;            // [10, 1000000]
  std::uint64_t seed = 1;
  // Resample when N_eff < resample_threshold · N; 1 resamples at every weighted step as Algorithm 1 does.
  double resample_threshold = 0.5;  // (0, 1]
  // Likelihood floor added to every particle's weight factor: an outlier read (a tag misplaced by more
  // than the model allows) cannot wipe out the whole particle set.
  double likelihood_floor = 1e-3;   // [0, 1)
  bool use_no_tag = true;           // weight polls without a tag (Algorithm 1, line 12)
  // Regularized resampling (Musso, Oudjane & Le Gland 2001): each resampled particle is moved by a draw of
  // a Gaussian kernel of covariance (h · h_opt)² Σ, Σ the weighted cloud's covariance before resampling and
  // h_opt = (4 / (N (d + 2)))^(1/(d+4)) with d = 3. Why: with motion noise set from a calibration drive
  // (small), resampling collapses the cloud in the direction the tags observe least (the heading of a robot
  // that translates without turning), and a wrong initial heading can then never be corrected. 0 = off.
  // 0.5 chosen on held-out robots (simulator seeds 9-16, noise from each one's calibration drive, four
  // paths): mean error 17.8 mm against 40.4 (off, 2 of 32 runs lost), 19.7 (1) and diverging at 2.
  double regularization = 0.5;      // [0, 10], factor h on h_opt
  void addParameters(rfid_core::ParameterTable& table, const std::string& prefix);
  void validate() const;
};

class Mcpf : public FloorEstimator {
 public:
  // `map` must outlive the filter (it is searched for the tags near each particle on "no tag" polls).
  Mcpf(const MecanumMotionModel& motion, const FloorMeasurementModel& measurement, const FloorMap& map,
       const McpfParams& params = {});

  const char* name() const override { return "mcpf"; }
  void initialize(const PoseVector& pose, const Eigen::Matrix3d& covariance) override;
  void step(const FloorStep& step) override;
  // Weighted mean (circular mean of the heading).
  PoseVector pose() const override;
  Eigen::Matrix3d covariance() const override;

  const std::vector<PoseVector>& particles() const { return particles_; }
  const std::vector<double>& weights() const { return weights_; }  // normalized
  double effectiveSampleSize() const;
  std::size_t resamplings() const { return resamplings_; }
  // Steps in which every particle had (numerically) zero likelihood: weights were left unchanged.
  std::size_t degenerateUpdates() const { return degenerate_updates_; }

 private:
  void resample();
  // Cholesky-type factor of the weighted cloud covariance, for the regularization kernel.
  Eigen::Matrix3d kernelFactor() const;

  MecanumMotionModel motion_;
  FloorMeasurementModel measurement_;
  const FloorMap& map_;
  McpfParams params_;
  std::mt19937_64 rng_;
  std::vector<PoseVector> particles_;
  std::vector<PoseVector> scratch_;
  std::vector<int> sources_;  // resampling's source index per new particle
  std::vector<double> weights_;
  std::vector<double> likelihood_;
  std::size_t resamplings_ = 0;
  std::size_t degenerate_updates_ = 0;
};

}  // namespace rfid_floor_localizer
