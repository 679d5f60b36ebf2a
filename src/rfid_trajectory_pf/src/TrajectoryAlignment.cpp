#include "rfid_trajectory_pf/TrajectoryAlignment.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rfid_trajectory_pf {

Eigen::Vector2d RigidTransform2D::apply(const Eigen::Vector2d& p) const {
  const double c = std::cos(rotation), s = std::sin(rotation);
  return {c * p.x() - s * p.y() + translation.x(), s * p.x() + c * p.y() + translation.y()};
}

RigidTransform2D TrajectoryAlignment::fit(const std::vector<Eigen::Vector2d>& est,
                                          const std::vector<Eigen::Vector2d>& ref) {
  if (est.size() != ref.size()) throw std::invalid_argument("TrajectoryAlignment: sizes differ");
  if (est.size() < 2) throw std::invalid_argument("TrajectoryAlignment: fewer than 2 points");
  Eigen::Vector2d mean_e = Eigen::Vector2d::Zero(), mean_r = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < est.size(); ++i) {
    mean_e += est[i];
    mean_r += ref[i];
  }
  mean_e /= static_cast<double>(est.size());
  mean_r /= static_cast<double>(ref.size());
  // In 2D the rotation of the SVD solution has a closed form: θ = atan2(Σ a×b, Σ a·b) over centred pairs.
  double dot = 0.0, cross = 0.0;
  for (std::size_t i = 0; i < est.size(); ++i) {
    const Eigen::Vector2d a = est[i] - mean_e, b = ref[i] - mean_r;
    dot += a.dot(b);
    cross += a.x() * b.y() - a.y() * b.x();
  }
  RigidTransform2D t;
  t.rotation = (dot == 0.0 && cross == 0.0) ? 0.0 : std::atan2(cross, dot);
  t.translation = mean_r - RigidTransform2D{t.rotation, Eigen::Vector2d::Zero()}.apply(mean_e);
  return t;
}

AlignmentResult TrajectoryAlignment::align(const std::vector<Eigen::Vector2d>& est,
                                           const std::vector<Eigen::Vector2d>& ref) {
  AlignmentResult r;
  r.transform = fit(est, ref);
  r.points = est.size();
  double sum = 0.0, sum_sq = 0.0;
  for (std::size_t i = 0; i < est.size(); ++i) {
    const double e = (r.transform.apply(est[i]) - ref[i]).norm();
    sum += e;
    sum_sq += e * e;
    r.max_error = std::max(r.max_error, e);
  }
  r.mean_error = sum / static_cast<double>(est.size());
  r.rms_error = std::sqrt(sum_sq / static_cast<double>(est.size()));
  r.final_deviation = (est.back() - est.front()).norm();
  return r;
}

AlignmentResult TrajectoryAlignment::alignByStamp(const std::vector<rfid_core::StampedPose>& estimate,
                                                  const std::vector<rfid_core::StampedPose>& reference) {
  std::vector<Eigen::Vector2d> est, ref;
  for (const auto& p : estimate) {
    rfid_core::StampedPose r;
    if (!rfid_core::interpolatePose(reference, p.stamp, r)) continue;
    est.push_back(p.position.head<2>());
    ref.push_back(r.position.head<2>());
  }
  if (est.size() < 2)
    throw std::invalid_argument("TrajectoryAlignment: fewer than 2 estimate poses lie within the reference's time span");
  return align(est, ref);
}

}  // namespace rfid_trajectory_pf
