// The phase observation of one pair of reads of a tag by the same antenna on the same channel, a short time
// apart (issue 16). A reader reports phi = 4*pi*d/lambda + offset (mod P), where the offset (tag, antenna
// cable, reader) is unknown but the same for both reads, so it cancels in the difference:
//   dphi = phi_new - phi_old = 4*pi/lambda * (|x - a_new| - |x - a_old|)   (mod P)
// with P = 2*pi, or P = pi for readers with the pi ambiguity (ThingMagic). No per-tag calibration.
//
// Likelihood of a tag at x: a robust wrapped mixture on the circle of period P,
//   (1 - eps) * vonMises(theta; kappa) + eps * uniform,   theta = 2*pi/P * wrap_P(dphi - predicted(x)),
// the uniform part for reads that multipath, a collision or a wrong pose turned into garbage. kappa comes from
// the standard deviation of the residual: twice the per-read phase noise plus the antenna pose error over
// the baseline (PhaseNoiseModel), matched through the mean resultant length (A1(kappa) = exp(-sigma^2 / 2),
// which a wrapped normal of that sigma has), so that small kappa is not overconfident.
//
// The per-particle loop is a table lookup: the wrapped residual (one floor) indexes kTableSize bins of the
// log mixture built once per pair, so a particle costs two distances, a floor and a load.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>

namespace rfid_tag_mapper {

constexpr double kSpeedOfLight = 299792458.0;  // m/s

// What makes the residual of a pair spread: everything is a standard deviation.
struct PhaseNoiseModel {
  double phase_sd = 0.1;          // rad per read (reader jitter; both reads count)
  double position_sd = 0.05;      // m: absolute antenna position error (AMCL); enters as a common shift of both
                                  // antennas, which changes the distance difference by sd * |u_new - u_old|
  double baseline_sd_per_m = 0.02;  // m of error in the old antenna position relative to the new, per m of
                                  // baseline: odometry's relative error (or the localisation's jitter
                                  // when the baseline comes from map poses; then set it larger)
  double baseline_sd_min = 0.002;   // m: relative error at any baseline (pose interpolation, timing)
  // Residual standard deviation (rad, unwrapped) of a pair with this baseline (m) and wavenumber k = 4 pi / lambda
  // (rad/m) for a tag about `range` m from the antenna.
  double residualSd(double baseline, double wavenumber, double range) const;
  // The antenna pose error's share of it alone (rad): what a learned PhaseResidualModel, which holds the
  // reader noise and multipath, is combined with.
  double poseSd(double baseline, double wavenumber, double range) const;
};

// One pair, in the map frame, ready for the particles.
struct PhasePairInput {
  Eigen::Vector3d antenna_new = Eigen::Vector3d::Zero();  // antenna phase centre at the newer read
  Eigen::Vector3d antenna_old = Eigen::Vector3d::Zero();  // at the older read (from the odometry baseline)
  double dphi = 0.0;        // phi_new - phi_old, rad (any value; it is wrapped)
  double wavenumber = 0.0;  // 4 pi f / c, rad/m
  double period = 2.0 * M_PI;  // P: 2 pi, or pi for readers with the pi ambiguity
  float weight = 1.0f;      // the log-likelihood is multiplied by it (tempering; shared reads)
  float rss = std::numeric_limits<float>::quiet_NaN();  // dBm, the weaker read's (PhaseResidualModel)
};

class PhaseLikelihood {
 public:
  static constexpr int kTableSize = 1024;

  // kappa of a von Mises whose mean resultant length is that of a wrapped normal with this sd (rad, on the
  // circle of period 2 pi). Best & Fisher's inverse of A1 (Fisher 1993, Statistical analysis of circular data,
  // eq. 4.40). sd 0 -> a large finite kappa.
  static double kappaFromSd(double sd);
  // log I0(kappa), overflow-free.
  static double logBesselI0(double kappa);

  // The mixture for this kappa (on the 2 pi circle after scaling) and outlier share eps in [0, 1).
  PhaseLikelihood(double kappa, double outlier_probability);
  // log density at theta (rad, any value; wrapped to the 2 pi circle): exact, for tests and callers.
  double logDensity(double theta) const;
  // log density of the pair's residual for a tag at x (map frame), exact (no table).
  static double pairLogLikelihood(const PhasePairInput& pair, const Eigen::Vector3d& x, double kappa,
                                  double outlier_probability);
  // Adds weight * log p(pair | particle) to every particle; particles are origin + scale * q (qz may be null:
  // z = origin.z()). Returns the largest log-weight after the update.
  float apply(const PhasePairInput& pair, int n, const std::int16_t* qx, const std::int16_t* qy,
              const std::int16_t* qz, const Eigen::Vector3d& origin, double scale, float* log_w) const;
  double kappa() const { return kappa_; }
  const std::array<float, kTableSize>& table() const { return table_; }

 private:
  double kappa_, eps_, log_norm_;
  std::array<float, kTableSize> table_;  // log density at the bin centres theta_j = 2 pi (j + 0.5) / kTableSize
};

}  // namespace rfid_tag_mapper
