#include "rfid_sensor_model/OdometryNoiseLearner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>

namespace rfid_sensor_model {

namespace {
double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

// Increment from pose a to pose b in a's frame.
Eigen::Vector3d increment(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double c = std::cos(a.z()), s = std::sin(a.z());
  const double dx = b.x() - a.x(), dy = b.y() - a.y();
  return {c * dx + s * dy, -s * dx + c * dy, wrap(b.z() - a.z())};
}

// Samples of an error whose std is p·u + q·v: minimises the negative log-likelihood over p, q >= 0 (grid on a
// log scale, then two refinements around the best point).
struct LinearStdSample {
  double u = 0.0, v = 0.0;  // sum over the window of the per-step terms: variance = Σ (p u_s + q v_s)²
  double uu = 0.0, uv = 0.0, vv = 0.0;
  double error = 0.0;
  double weight = 1.0;
};

std::pair<double, double> fitLinearStd(const std::vector<LinearStdSample>& samples) {
  const auto nll = [&](double p, double q) {
    double sum = 0.0;
    for (const auto& s : samples) {
      const double var = p * p * s.uu + 2.0 * p * q * s.uv + q * q * s.vv + 1e-12;
      sum += s.weight * (0.5 * std::log(var) + 0.5 * s.error * s.error / var);
    }
    return sum;
  };
  // Candidates: 0 and a log grid 1e-4 .. 1.
  std::vector<double> grid{0.0};
  for (int i = 0; i <= 40; ++i) grid.push_back(std::pow(10.0, -4.0 + 0.1 * i));
  double best_p = 0.0, best_q = 0.0, best = std::numeric_limits<double>::infinity();
  for (const double p : grid)
    for (const double q : grid) {
      const double v = nll(p, q);
      if (v < best) best = v, best_p = p, best_q = q;
    }
  for (double factor : {1.26, 1.06, 1.01}) {  // refine multiplicatively around the grid optimum
    const double p0 = best_p, q0 = best_q;
    for (int i = -4; i <= 4; ++i)
      for (int j = -4; j <= 4; ++j) {
        const double p = p0 > 0 ? p0 * std::pow(factor, i) : (i <= 0 ? 0.0 : 1e-4 * std::pow(factor, i));
        const double q = q0 > 0 ? q0 * std::pow(factor, j) : (j <= 0 ? 0.0 : 1e-4 * std::pow(factor, j));
        const double v = nll(p, q);
        if (v < best) best = v, best_p = p, best_q = q;
      }
  }
  return {best_p, best_q};
}
}  // namespace

void OdometryNoiseLearner::add(const Eigen::Vector3d& truth, const Eigen::Vector3d& odometry) {
  if (!truth.allFinite() || !odometry.allFinite())
    throw std::invalid_argument("OdometryNoiseLearner::add: pose not finite");
  if (sequences_.empty()) sequences_.emplace_back();
  if (have_last_) {
    const Eigen::Vector3d ut = increment(last_truth_, truth), uo = increment(last_odometry_, odometry);
    Step s;
    // The std's terms from the true increment: the odometry's own turn contains the error being fitted
    // (a straight step that odometry reports as a 0.004 rad turn would "explain" its error as 100 % of it).
    s.turn = std::abs(ut.z());
    s.length = std::hypot(ut.x(), ut.y());
    s.heading_error = wrap(ut.z() - uo.z());
    s.along = ut.x() - uo.x();
    s.across = ut.y() - uo.y();
    sequences_.back().push_back(s);
  }
  last_truth_ = truth;
  last_odometry_ = odometry;
  have_last_ = true;
}

void OdometryNoiseLearner::startSequence() {
  if (!sequences_.empty() && !sequences_.back().empty()) sequences_.emplace_back();
  have_last_ = false;
}

std::size_t OdometryNoiseLearner::steps() const {
  std::size_t n = 0;
  for (const auto& s : sequences_) n += s.size();
  return n;
}

OdometryNoise OdometryNoiseLearner::learn(int horizon_steps) const {
  if (horizon_steps < 1 || horizon_steps > 1000000)
    throw std::runtime_error("OdometryNoiseLearner: horizon_steps = " + std::to_string(horizon_steps) +
                             " must be in [1, 1e6]");
  const std::size_t n = steps();
  if (n < 10) throw std::runtime_error("OdometryNoiseLearner: needs at least 10 odometry steps, got " + std::to_string(n));
  // Heading: non-overlapping windows of L = 1, 2, 4, ... <= horizon steps; each L has total weight 1.
  std::vector<LinearStdSample> heading;
  for (int length = 1; length <= horizon_steps; length *= 2) {
    const std::size_t first = heading.size();
    for (const auto& seq : sequences_) {
      for (std::size_t start = 0; start + length <= seq.size(); start += length) {
        LinearStdSample w;
        for (int k = 0; k < length; ++k) {
          const Step& s = seq[start + k];
          // Per-step variance (a turn + b length)²: the window sums its steps' squared terms.
          w.uu += s.turn * s.turn;
          w.uv += s.turn * s.length;
          w.vv += s.length * s.length;
          w.error += s.heading_error;
        }
        if (w.uu + w.vv > 0.0) heading.push_back(w);
      }
    }
    const std::size_t count = heading.size() - first;
    for (std::size_t i = first; i < heading.size(); ++i) heading[i].weight = 1.0 / static_cast<double>(count);
    if (length > static_cast<int>(n)) break;
  }
  std::vector<LinearStdSample> position;
  for (const auto& seq : sequences_) {
    for (const Step& s : seq) {
      for (const double e : {s.along, s.across}) {
        LinearStdSample w;
        w.uu = s.length * s.length;
        w.uv = s.length * s.turn;
        w.vv = s.turn * s.turn;
        w.error = e;
        if (w.uu + w.vv > 0.0) position.push_back(w);
      }
    }
  }
  OdometryNoise out;
  out.known = true;
  std::tie(out.rot_per_rot, out.rot_per_trans) = fitLinearStd(heading);
  std::tie(out.trans_per_trans, out.trans_per_rot) = fitLinearStd(position);
  out.steps = static_cast<long long>(n);
  out.horizon_steps = horizon_steps;
  return out;
}

}  // namespace rfid_sensor_model
