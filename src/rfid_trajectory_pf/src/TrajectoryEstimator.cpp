#include "rfid_trajectory_pf/TrajectoryEstimator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace rfid_trajectory_pf {

namespace {
TrajectoryFilterParams widenedFilterParams(const TrajectoryEstimatorParams& p,
                                           const rfid_sensor_model::FingerprintModel* model) {
  TrajectoryFilterParams f = p.filter;
  if (p.motion_from_model && model != nullptr && model->odometryNoise().known) {
    const auto& noise = model->odometryNoise();
    f.motion.rot_per_rot = noise.rot_per_rot;
    f.motion.rot_per_trans = noise.rot_per_trans;
    f.motion.trans_per_trans = noise.trans_per_trans;
    f.motion.trans_per_rot = noise.trans_per_rot;
  }
  f.motion.rot_per_rot = std::hypot(f.motion.rot_per_rot, p.rot_noise_scale);
  return f;
}
}  // namespace

TrajectoryEstimate parseTrajectoryEstimate(const std::string& name) {
  if (name == "best") return TrajectoryEstimate::kBest;
  if (name == "mean") return TrajectoryEstimate::kMean;
  if (name == "smoothed") return TrajectoryEstimate::kSmoothed;
  throw std::invalid_argument("parameter estimate = '" + name + "' is none of best, mean, smoothed");
}

std::string trajectoryEstimateName(TrajectoryEstimate e) {
  switch (e) {
    case TrajectoryEstimate::kMean: return "mean";
    case TrajectoryEstimate::kSmoothed: return "smoothed";
    case TrajectoryEstimate::kBest: break;
  }
  return "best";
}

std::vector<StampedPose2D> TrajectoryEstimator::trajectory(TrajectoryEstimate kind) const {
  switch (kind) {
    case TrajectoryEstimate::kMean: return mean_trajectory_;
    case TrajectoryEstimate::kSmoothed: return filter_.smoothedTrajectory();
    case TrajectoryEstimate::kBest: break;
  }
  return filter_.bestTrajectory();
}

void TrajectoryEstimatorParams::addParameters(rfid_core::ParameterTable& t) {
  filter.addParameters(t);
  t.add("motion/from_model", motion_from_model,
        "take the motion noise from the fingerprint model's odometry_noise when it has one");
  t.addChoice<TrajectoryEstimate>("estimate", estimate,
                                  {{"best", TrajectoryEstimate::kBest}, {"mean", TrajectoryEstimate::kMean},
                                   {"smoothed", TrajectoryEstimate::kSmoothed}},
                                  "published trajectory (best: the paper)");
  odometry.addParameters(t, "odometry/");
  t.addTexts("antennas", antennas, "accepted antenna frames; empty = all queried ones");
  t.add("odometry_wait", odometry_wait, 0.0, 1e6,
        "s; a round odometry has not reached is processed once a later round is this much newer");
  t.add("rot_noise_scale", rot_noise_scale, 0.0, 10.0, "lambda of Vorst & Zell Fig. 7: added rotation noise");
  t.add("max_pending", max_pending, 1, 1000000, "rounds waiting for odometry at most (then the oldest is dropped)");
  t.addRealOrOff("density_tolerance", density_tolerance, 1.0, 100.0,
                 "factor by which tag/antenna pairs per round may differ from the model's training rounds");
}

void TrajectoryEstimatorParams::validate() const {
  TrajectoryEstimatorParams copy = *this;
  rfid_core::ParameterTable t("trajectory estimator");
  copy.addParameters(t);
  t.validate();
}

TrajectoryEstimator::TrajectoryEstimator(std::shared_ptr<const rfid_sensor_model::FingerprintModel> model,
                                         const TrajectoryEstimatorParams& params)
    : params_((params.validate(), params)),
      model_(model),
      filter_(model, widenedFilterParams(params, model.get())),
      odometry_(params.odometry),
      builder_(params.antennas),
      corruption_rng_(params.filter.seed ^ 0x9E3779B97F4A7C15ull) {}

void TrajectoryEstimator::addOdometry(double stamp, const Pose2& pose) {
  odometry_.add(stamp, pose);
  if (!started_ && !odometry_.empty()) {
    // The trajectory starts in the odometry frame at the first odometry pose (the paper's x_0).
    Pose2 first;
    odometry_.poseAt(odometry_.oldestStamp(), first);
    filter_.reset(first, odometry_.oldestStamp());
    last_step_stamp_ = odometry_.oldestStamp();
    last_odom_pose_ = first;
    odometry_trajectory_.assign(1, {last_step_stamp_, first});
    mean_trajectory_.assign(1, {last_step_stamp_, first});
    started_ = true;
  }
}

void TrajectoryEstimator::addInventory(const rfid_sensor_model::InventoryRound& round) {
  ++counters_.inventories;
  if (!started_) {
    ++counters_.inventories_no_odometry;
    return;
  }
  if (!std::isfinite(round.stamp) || !(round.stamp > last_step_stamp_)) {
    ++counters_.inventories_out_of_order;
    return;
  }
  // Keep the queue in stamp order; an exact duplicate stamp counts as out of order.
  auto pos = std::upper_bound(pending_.begin(), pending_.end(), round.stamp,
                              [](double t, const rfid_sensor_model::InventoryRound& r) { return t < r.stamp; });
  if (pos != pending_.begin() && (pos - 1)->stamp == round.stamp) {
    ++counters_.inventories_out_of_order;
    return;
  }
  pending_.insert(pos, round);
  while (pending_.size() > static_cast<std::size_t>(params_.max_pending)) {
    pending_.pop_front();
    ++counters_.inventories_queue_overflow;
  }
}

void TrajectoryEstimator::setAntennaMount(const std::string& frame, const AntennaMount& mount) {
  filter_.setAntennaMount(builder_.antennaId(frame), mount);
  mounted_.insert(frame);
}

void TrajectoryEstimator::restart() {
  corrections_before_ += filter_.corrections();
  resamplings_before_ += filter_.resamplings();
  odometry_before_ = odometryCounters();
  counters_.inventories_discarded_at_restart += pending_.size();
  ++counters_.restarts;
  pending_.clear();
  odometry_ = OdometryTracker(params_.odometry);
  filter_.reset(Pose2{}, 0.0);  // frees the old trajectories and fingerprints now, not at the next odometry
  corruption_rng_.seed(params_.filter.seed ^ 0x9E3779B97F4A7C15ull);
  started_ = false;
  last_step_stamp_ = 0.0;
  last_odom_pose_ = Pose2{};
  odometry_trajectory_.clear();
  mean_trajectory_.clear();
}

OdometryCounters TrajectoryEstimator::odometryCounters() const {
  OdometryCounters c = odometry_.counters();
  c.messages += odometry_before_.messages;
  c.out_of_order += odometry_before_.out_of_order;
  c.jumps += odometry_before_.jumps;
  c.gaps += odometry_before_.gaps;
  c.non_finite += odometry_before_.non_finite;
  return c;
}

std::vector<StepReport> TrajectoryEstimator::process(bool flush) {
  std::vector<StepReport> reports;
  while (!pending_.empty()) {
    const auto& round = pending_.front();
    Pose2 odom_pose;
    if (odometry_.poseAt(round.stamp, odom_pose)) {
      stepWith(round, odom_pose, reports);
    } else if (round.stamp < odometry_.oldestStamp()) {
      ++counters_.inventories_no_odometry;
    } else if (flush || pending_.back().stamp - round.stamp > params_.odometry_wait) {
      odometry_.poseAt(odometry_.newestStamp(), odom_pose);
      ++counters_.inventories_stale_odometry;
      stepWith(round, odom_pose, reports);
    } else {
      break;
    }
    pending_.pop_front();
  }
  return reports;
}

void TrajectoryEstimator::stepWith(const rfid_sensor_model::InventoryRound& round, const Pose2& odom_pose,
                                   std::vector<StepReport>& reports) {
  Pose2 increment = between(last_odom_pose_, odom_pose);
  if (params_.rot_noise_scale > 0.0) {
    std::normal_distribution<double> unit(0.0, 1.0);
    increment.theta += params_.rot_noise_scale * std::abs(increment.theta) * unit(corruption_rng_);
  }
  const auto fingerprint = builder_.build(round);
  if (fingerprint.keys.empty()) {
    ++counters_.inventories_empty;
  } else {
    ++counters_.fingerprints;
    counters_.fingerprint_keys += fingerprint.keys.size();
  }
  reports.push_back(filter_.step(round.stamp, increment, &fingerprint));
  // The baseline integrates the same (possibly corrupted) increments the filter sees.
  odometry_trajectory_.push_back({round.stamp, compose(odometry_trajectory_.back().pose, increment)});
  Pose2 mean;
  double covariance[9];
  filter_.meanAndCovariance(mean, covariance);
  mean_trajectory_.push_back({round.stamp, mean});
  last_odom_pose_ = odom_pose;
  last_step_stamp_ = round.stamp;
  ++counters_.steps;
}

FingerprintDensity TrajectoryEstimator::fingerprintDensity() const {
  FingerprintDensity d;
  d.fingerprints = counters_.fingerprints;
  if (d.fingerprints > 0) {
    d.keys_per_round = static_cast<double>(counters_.fingerprint_keys) / static_cast<double>(d.fingerprints);
  }
  d.model_keys_per_round = model_->info().keys_per_round;
  if (d.keys_per_round > 0.0 && d.model_keys_per_round > 0.0) {
    const double ratio = d.keys_per_round / d.model_keys_per_round;
    d.factor = std::max(ratio, 1.0 / ratio);
  }
  d.mismatch = params_.density_tolerance > 0.0 && d.factor > params_.density_tolerance &&
               d.fingerprints >= FingerprintDensity::kMinFingerprints;
  return d;
}

std::string FingerprintDensity::describe() const {
  char text[200];
  if (model_keys_per_round > 0.0) {
    std::snprintf(text, sizeof text, "%.1f tag/antenna pairs per round over %zu rounds, the model was learned on %.1f",
                  keys_per_round, fingerprints, model_keys_per_round);
  } else {
    std::snprintf(text, sizeof text, "%.1f tag/antenna pairs per round over %zu rounds (the model file does not say "
                  "how many it was learned on)", keys_per_round, fingerprints);
  }
  return text;
}

EstimatorCounters TrajectoryEstimator::counters() const {
  EstimatorCounters c = counters_;
  c.corrections = corrections_before_ + filter_.corrections();
  c.resamplings = resamplings_before_ + filter_.resamplings();
  c.reads_unknown_antenna = builder_.unknownAntennaReads();
  return c;
}

}  // namespace rfid_trajectory_pf
