#include "rfid_floor_localizer/FloorLocalizer.h"

#include <cmath>
#include <iterator>
#include <stdexcept>

namespace rfid_floor_localizer {

void FloorLocalizerParams::validate() const {
  auto fail = [](const std::string& problem) { throw rfid_core::ParameterError("floor localizer", "estimators", problem); };
  if (estimators.empty()) fail("must name at least one of mcpf, qekf, qefir");
  for (std::size_t i = 0; i < estimators.size(); ++i) {
    const std::string& e = estimators[i];
    if (e != "mcpf" && e != "qekf" && e != "qefir") {
      fail("names an unknown estimator '" + e + "' (allowed: mcpf, qekf, qefir)");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (estimators[j] == e) fail("names '" + e + "' twice");
    }
  }
  FloorLocalizerParams copy = *this;
  rfid_core::ParameterTable t("floor localizer");
  copy.addParameters(t);
  t.validate();
}

void FloorLocalizerParams::addParameters(rfid_core::ParameterTable& t) {
  t.addTexts("estimators", estimators, "estimators run side by side: mcpf, qekf, qefir (a list or \"mcpf,qekf\")");
  t.add("seed", mcpf.seed, 2147483647, "random seed of the MCPF");
  measurement.addParameters(t);
  motion.addParameters(t);
  mcpf.addParameters(t, "mcpf_");
  qefir.addParameters(t, "qefir_");
  global.addParameters(t);
  t.add("max_translation_step", max_translation_step, 1e-3, 100.0, "m; a longer odometry increment is a jump");
  t.add("max_rotation_step", max_rotation_step, 1e-3, M_PI, "rad; a larger odometry rotation is a jump");
}

FloorLocalizer::FloorLocalizer(const FloorMap& map, const rfid_sensor_model::DetectionArea& area,
                               const FloorLocalizerParams& params)
    : map_(map),
      params_(params),
      motion_((params.validate(), params.motion)),
      measurement_(area, params.measurement),
      global_(measurement_, params.global) {
  for (const std::string& e : params_.estimators) {
    if (e == "mcpf") estimators_.push_back(std::make_unique<Mcpf>(motion_, measurement_, map_, params_.mcpf));
    if (e == "qekf") estimators_.push_back(std::make_unique<Qekf>(motion_, measurement_));
    if (e == "qefir") estimators_.push_back(std::make_unique<Qefir>(motion_, measurement_, params_.qefir));
  }
}

const FloorEstimator* FloorLocalizer::estimator(const std::string& name) const {
  for (const auto& e : estimators_) {
    if (name == e->name()) return e.get();
  }
  return nullptr;
}

void FloorLocalizer::addCouplingError(double stamp, double phi_e) {
  if (!std::isfinite(phi_e) || !std::isfinite(stamp)) return;
  coupling_.emplace_back(stamp, phi_e);
  while (coupling_.size() > 64) coupling_.pop_front();
}

double FloorLocalizer::couplingAt(double stamp) {
  // The newest value not after the odometry stamp; a later one stays for the next step, so the cumulative
  // error is never lost, only attributed one step late.
  while (!coupling_.empty() && coupling_.front().first <= stamp + 1e-9) {
    last_coupling_ = coupling_.front().second;
    coupling_.pop_front();
  }
  return last_coupling_;
}

FloorReadCheck checkFloorRead(const FloorMap& map, const std::vector<std::string>& uids) {
  FloorReadCheck check;
  std::size_t known = 0;
  for (const std::string& uid : uids) {
    const FloorTag* t = map.find(uid);
    if (t == nullptr) {
      ++check.unknown;
      continue;
    }
    ++known;
    check.tag = t;
  }
  if (uids.size() >= 2) {
    check.multi = true;
    check.use = false;
    check.tag = nullptr;
  }
  // A tag the map does not know gives neither a position nor "no tag": as if not polled.
  if (!uids.empty() && known == 0) check.use = false;
  return check;
}

void FloorLocalizer::addRead(double stamp, const std::vector<std::string>& uids) {
  ++counters_.reads;
  const FloorReadCheck check = checkFloorRead(map_, uids);
  counters_.unknown_uids += check.unknown;
  if (check.multi) ++counters_.multi_tag_reads;
  if (!check.use) return;
  const FloorTag* tag = check.tag;
  if (!std::isfinite(stamp)) return;
  if (tag != nullptr) ++counters_.tag_reads;
  // Kept in stamp order (polls arrive almost in order, so this inserts at or near the back); a bounded
  // queue, so that polls stamped far in the future cannot pile up.
  auto it = pending_.end();
  while (it != pending_.begin() && std::prev(it)->stamp > stamp) --it;
  pending_.insert(it, {stamp, tag});
  if (pending_.size() > kMaxPendingPolls) pending_.pop_front();
}

bool FloorLocalizer::addOdometry(double stamp, const PoseVector& odom_pose) {
  ++counters_.odometry_messages;
  if (!std::isfinite(stamp) || !odom_pose.allFinite()) {
    ++counters_.odometry_jumps;
    return false;
  }
  if (!have_odom_) {
    have_odom_ = true;
    last_stamp_ = stamp;
    last_odom_ = odom_pose;
    last_coupling_ = couplingAt(stamp);
    // Polls before the first odometry have no pose to go with: only their counters remain.
    const std::size_t before = pending_.size();
    dropPollsUpTo(stamp);
    counters_.polls_before_odometry += before - pending_.size();
    return false;
  }
  if (stamp <= last_stamp_) {
    ++counters_.odometry_out_of_order;
    return false;
  }
  const double previous_coupling = last_coupling_;
  const double coupling = couplingAt(stamp);
  const Eigen::Vector2d dp = rotation2(last_odom_.z()).transpose() * (odom_pose.head<2>() - last_odom_.head<2>());
  const double dtheta = wrapAngle(odom_pose.z() - last_odom_.z());
  FloorStep step;
  step.u << dp.x(), dp.y(), dtheta, coupling - previous_coupling;
  step.dt = stamp - last_stamp_;
  last_stamp_ = stamp;
  last_odom_ = odom_pose;
  if (dp.norm() > params_.max_translation_step || std::abs(dtheta) > params_.max_rotation_step) {
    ++counters_.odometry_jumps;
    dropPollsUpTo(stamp);
    return false;
  }

  // Polls that ended up to this odometry stamp belong to this step; later ones wait.
  bool polled = false;
  const FloorTag* detected = nullptr;
  const bool was_localized = global_.localized();
  while (!pending_.empty() && pending_.front().stamp <= stamp + 1e-9) {
    const Poll poll = pending_.front();
    pending_.pop_front();
    polled = true;
    if (poll.tag != nullptr) detected = poll.tag;
    if (!global_.localized()) {
      if (poll.tag == nullptr) {
        global_.addNoTag();
      } else {
        ++counters_.reads_before_localization;
        global_.addDetection(poll.tag->uid, poll.tag->position, odom_pose);
      }
    }
  }
  if (!was_localized) {
    if (!global_.localized()) return false;
    ++counters_.global_localizations;
    for (auto& e : estimators_) e->initialize(global_.pose(), global_.covariance());
    return true;
  }
  step.observation = detected ? ReaderObservation::kTag : (polled ? ReaderObservation::kNoTag : ReaderObservation::kNotPolled);
  if (detected) step.tag_position = detected->position;
  for (auto& e : estimators_) e->step(step);
  ++counters_.steps;
  return true;
}

void FloorLocalizer::dropPollsUpTo(double stamp) {
  while (!pending_.empty() && pending_.front().stamp <= stamp + 1e-9) pending_.pop_front();
}

PoseVector FloorLocalizer::mapFromOdom(const FloorEstimator& estimator) const {
  return compose(estimator.pose(), inverse(last_odom_));
}

}  // namespace rfid_floor_localizer
