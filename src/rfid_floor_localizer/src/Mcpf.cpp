#include "rfid_floor_localizer/Mcpf.h"

#include "rfid_core/SystematicResampler.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rfid_floor_localizer {

void McpfParams::addParameters(rfid_core::ParameterTable& t, const std::string& prefix) {
  t.add(prefix + "particles", particles, 10, 1000000, "MCPF particles");
  t.add(prefix + "resample_threshold", resample_threshold, 1e-6, 1.0,
        "resample when N_eff < threshold x N; 1 = every weighted step (Algorithm 1)");
  t.add(prefix + "likelihood_floor", likelihood_floor, 0.0, 0.999999,
        "lowest likelihood of a particle (robust to a missed or misplaced tag)");
  t.add(prefix + "use_no_tag", use_no_tag, "weight polls without a tag (Algorithm 1, line 12)");
  t.add(prefix + "regularization", regularization, 0.0, 10.0,
        "regularized resampling: kernel bandwidth as a factor on the optimal h for N particles in 3D (0 = off)");
}

void McpfParams::validate() const {
  McpfParams copy = *this;
  rfid_core::ParameterTable t("mcpf");
  copy.addParameters(t, "");
  t.validate();
}

Mcpf::Mcpf(const MecanumMotionModel& motion, const FloorMeasurementModel& measurement, const FloorMap& map,
           const McpfParams& params)
    : motion_(motion), measurement_(measurement), map_(map), params_(params), rng_(params.seed) {
  params_.validate();
  const auto n = static_cast<std::size_t>(params_.particles);
  particles_.assign(n, PoseVector::Zero());
  scratch_.assign(n, PoseVector::Zero());
  weights_.assign(n, 1.0 / static_cast<double>(n));
  likelihood_.assign(n, 1.0);
}

void Mcpf::initialize(const PoseVector& pose, const Eigen::Matrix3d& covariance) {
  // The initial covariance may be singular (an exactly known pose): the LDLT factor copes with that.
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(covariance);
  const Eigen::Matrix3d l = ldlt.transpositionsP().transpose() * Eigen::Matrix3d(ldlt.matrixL()) *
                            ldlt.vectorD().cwiseMax(0.0).cwiseSqrt().asDiagonal();
  std::normal_distribution<double> n01(0.0, 1.0);
  for (auto& p : particles_) {
    p = pose + l * Eigen::Vector3d(n01(rng_), n01(rng_), n01(rng_));
    p.z() = wrapAngle(p.z());
  }
  std::fill(weights_.begin(), weights_.end(), 1.0 / static_cast<double>(particles_.size()));
  resamplings_ = 0;
  degenerate_updates_ = 0;
}

void Mcpf::step(const FloorStep& step) {
  for (auto& p : particles_) p = MecanumMotionModel::apply(p, step.u, motion_.sampleNoise(step.u, rng_));
  if (step.observation == ReaderObservation::kNotPolled) return;
  if (step.observation == ReaderObservation::kNoTag && !params_.use_no_tag) return;

  const double speed = step.dt > 0.0 ? step.u.head<2>().norm() / step.dt : 0.0;
  const double edge = measurement_.edgeSigma(speed);
  const double reach = measurement_.reach(edge);
  const double floor = params_.likelihood_floor;
  const std::size_t n = particles_.size();
  if (step.observation == ReaderObservation::kTag) {
    for (std::size_t i = 0; i < n; ++i) {
      likelihood_[i] = floor + measurement_.detectionProbability(measurement_.predict(particles_[i], step.tag_position), edge);
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      const PoseVector antenna = measurement_.antennaPose(particles_[i]);
      const Eigen::Matrix2d rt = rotation2(antenna.z()).transpose();
      double none = 1.0;
      map_.forEachTagNear(antenna.head<2>(), reach, [&](const FloorTag& t) {
        none *= 1.0 - measurement_.detectionProbability(rt * (t.position - antenna.head<2>()), edge);
      });
      likelihood_[i] = floor + none;
    }
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += weights_[i] * likelihood_[i];
  if (!(sum > 1e-300) || !std::isfinite(sum)) {
    ++degenerate_updates_;
    return;
  }
  for (std::size_t i = 0; i < n; ++i) weights_[i] = weights_[i] * likelihood_[i] / sum;
  if (effectiveSampleSize() < params_.resample_threshold * static_cast<double>(n)) resample();
}

double Mcpf::effectiveSampleSize() const { return rfid_core::effectiveSampleSize(weights_); }

Eigen::Matrix3d Mcpf::kernelFactor() const {
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(covariance());
  return ldlt.transpositionsP().transpose() * Eigen::Matrix3d(ldlt.matrixL()) *
         ldlt.vectorD().cwiseMax(0.0).cwiseSqrt().asDiagonal();
}

void Mcpf::resample() {
  const std::size_t n = particles_.size();
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const double step = 1.0 / static_cast<double>(n);
  Eigen::Matrix3d kernel = Eigen::Matrix3d::Zero();
  if (params_.regularization > 0.0) {
    const double h_opt = std::pow(4.0 / (static_cast<double>(n) * 5.0), 1.0 / 7.0);
    kernel = params_.regularization * h_opt * kernelFactor();
  }
  rfid_core::SystematicResampler::resample(weights_, u01(rng_) * step, sources_);
  for (std::size_t i = 0; i < n; ++i) scratch_[i] = particles_[static_cast<std::size_t>(sources_[i])];
  if (params_.regularization > 0.0) {
    std::normal_distribution<double> n01(0.0, 1.0);
    for (auto& p : scratch_) {
      p += kernel * Eigen::Vector3d(n01(rng_), n01(rng_), n01(rng_));
      p.z() = wrapAngle(p.z());
    }
  }
  particles_.swap(scratch_);
  std::fill(weights_.begin(), weights_.end(), step);
  ++resamplings_;
}

PoseVector Mcpf::pose() const {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  double c = 0.0, s = 0.0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    p += weights_[i] * particles_[i].head<2>();
    c += weights_[i] * std::cos(particles_[i].z());
    s += weights_[i] * std::sin(particles_[i].z());
  }
  return PoseVector(p.x(), p.y(), std::atan2(s, c));
}

Eigen::Matrix3d Mcpf::covariance() const {
  const PoseVector m = pose();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    Eigen::Vector3d d = particles_[i] - m;
    d.z() = wrapAngle(d.z());
    cov += weights_[i] * d * d.transpose();
  }
  return cov;
}

}  // namespace rfid_floor_localizer
