#include "rfid_floor_localizer/FloorCalibration.h"

#include "rfid_core/Quantile.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "rfid_floor_localizer/MecanumMotionModel.h"

namespace rfid_floor_localizer {
namespace {

struct Pass {
  std::size_t tag = 0;
  std::size_t first = 0, last = 0;  // poll indices
  int reads = 0;
  double t_first = 0.0, t_last = 0.0;
  Eigen::Vector2d a_first = Eigen::Vector2d::Zero(), a_last = Eigen::Vector2d::Zero();
  Eigen::Vector2d centre() const { return 0.5 * (a_first + a_last); }
  double tc() const { return 0.5 * (t_first + t_last); }
  double chord() const { return (a_last - a_first).norm(); }
  Eigen::Vector2d velocity() const {
    const double dt = t_last - t_first;
    return dt > 0.0 ? Eigen::Vector2d((a_last - a_first) / dt) : Eigen::Vector2d::Zero();
  }
};

struct Stretch {
  std::size_t begin = 0, end = 0;        // odometry sample indices, inclusive
  Eigen::Vector2d dir_odom = Eigen::Vector2d::UnitX();
  Eigen::Vector2d dir_map = Eigen::Vector2d::UnitX();
  double direction_variance = 0.0;       // rad², of dir_map from the line fit through the tags
  double t_mid = 0.0;
  std::vector<std::size_t> passes;       // indices into the pass list, in time order
};

using rfid_core::quantile;  // type 7 (numpy's default), the project's one implementation

std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char buf[320];
  std::snprintf(buf, sizeof(buf), fmt, a, b, c, d);
  return buf;
}

// The least-squares fit of one regression b ≈ A x (x ≥ 0) and the standard error of each unknown on the
// active set (0 for unknowns held at the bound).
struct Regression {
  Eigen::VectorXd x, se;
};

// `independent`: how many independent observations the rows stand for. The rows share passes (every
// pair of passes on a stretch is a row), so their errors are correlated; the standard errors are widened
// by sqrt(rows / independent).
Regression regress(const Eigen::MatrixXd& a, const Eigen::VectorXd& b, std::size_t independent) {
  Regression r;
  r.x = nonNegativeLeastSquares(a, b);
  // Standard errors from the unconstrained problem's covariance (so that an unknown held at zero still
  // gets the bound the data allow), with the constrained fit's residual variance.
  const long dof = static_cast<long>(b.size()) - static_cast<long>(a.cols());
  r.se = Eigen::VectorXd::Zero(r.x.size());
  if (dof <= 0) return r;
  const double widen = static_cast<double>(b.size()) / static_cast<double>(std::max<std::size_t>(1, std::min<std::size_t>(independent, b.size())));
  const double s2 = widen * (a * r.x - b).squaredNorm() / static_cast<double>(dof);
  const Eigen::MatrixXd cov = s2 * (a.transpose() * a).completeOrthogonalDecomposition().pseudoInverse();
  for (int j = 0; j < r.x.size(); ++j) r.se(j) = std::sqrt(std::max(0.0, cov(j, j)));
  return r;
}

// The factor on a row of α from the fitted k² and its standard error: the estimate when it is resolved
// (more than two standard errors above zero), otherwise its 95 % upper bound (the drive can only bound it).
double rowScale(double k2, double se, bool& resolved) {
  resolved = k2 > 2.0 * se;
  return std::sqrt(std::max(0.0, resolved ? k2 : k2 + 2.0 * se));
}

}  // namespace

Eigen::VectorXd nonNegativeLeastSquares(const Eigen::MatrixXd& a, const Eigen::VectorXd& b) {
  const int n = static_cast<int>(a.cols());
  if (n > 12) throw std::invalid_argument("nonNegativeLeastSquares: at most 12 unknowns");
  Eigen::VectorXd best = Eigen::VectorXd::Zero(n);
  double best_cost = b.squaredNorm();
  for (unsigned mask = 1; mask < (1u << n); ++mask) {
    std::vector<int> cols;
    for (int j = 0; j < n; ++j) {
      if (mask & (1u << j)) cols.push_back(j);
    }
    Eigen::MatrixXd sub(a.rows(), static_cast<long>(cols.size()));
    for (std::size_t k = 0; k < cols.size(); ++k) sub.col(static_cast<long>(k)) = a.col(cols[k]);
    const Eigen::VectorXd y = sub.colPivHouseholderQr().solve(b);
    if (!y.allFinite() || (y.array() < 0.0).any()) continue;
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    for (std::size_t k = 0; k < cols.size(); ++k) x(cols[k]) = y(static_cast<long>(k));
    const double cost = (a * x - b).squaredNorm();
    if (cost < best_cost - 1e-15 * (1.0 + best_cost)) {
      best_cost = cost;
      best = x;
    }
  }
  return best;
}

FloorCalibration::FloorCalibration(const FloorMap& map, const FloorLocalizerConfig& base, const FloorCalibrationParams& params)
    : map_(map), base_(base), params_(params) {
  if (params_.radius_quantile <= 0.0 || params_.radius_quantile >= 1.0) {
    throw std::invalid_argument("FloorCalibration: radius_quantile must lie in (0, 1)");
  }
}

void FloorCalibration::addOdometry(double stamp, const PoseVector& odom_pose) {
  if (!std::isfinite(stamp) || !odom_pose.allFinite()) throw std::invalid_argument("FloorCalibration: non-finite odometry");
  odometry_.push_back({stamp, odom_pose});
}

void FloorCalibration::addPoll(double stamp, const std::vector<std::string>& uids) {
  if (!std::isfinite(stamp)) throw std::invalid_argument("FloorCalibration: non-finite poll stamp");
  Poll p{stamp, {}};
  for (const std::string& uid : uids) {
    const FloorTag* tag = map_.find(uid);
    if (!tag) {
      ++unknown_uids_;
      continue;
    }
    const std::size_t index = static_cast<std::size_t>(tag - map_.tags().data());
    if (std::find(p.tags.begin(), p.tags.end(), index) == p.tags.end()) p.tags.push_back(index);
  }
  polls_.push_back(std::move(p));
}

FloorCalibrationResult FloorCalibration::fit() const {
  if (odometry_.size() < 2) throw std::runtime_error("FloorCalibration: fewer than two odometry samples");
  std::vector<Odometry> odom = odometry_;
  std::stable_sort(odom.begin(), odom.end(), [](const Odometry& a, const Odometry& b) { return a.stamp < b.stamp; });
  // A reader that delivers a result twice sends two messages of one stamp: one poll.
  std::vector<Poll> polls = polls_;
  std::stable_sort(polls.begin(), polls.end(), [](const Poll& a, const Poll& b) { return a.stamp < b.stamp; });
  std::vector<Poll> merged;
  for (Poll& p : polls) {
    if (p.stamp < odom.front().stamp || p.stamp > odom.back().stamp) continue;  // no pose for it
    if (!merged.empty() && p.stamp - merged.back().stamp < 1e-6) {
      for (std::size_t t : p.tags) {
        if (std::find(merged.back().tags.begin(), merged.back().tags.end(), t) == merged.back().tags.end()) merged.back().tags.push_back(t);
      }
    } else {
      merged.push_back(std::move(p));
    }
  }

  const PoseVector offset = base_.localizer.measurement.antenna_offset;
  std::vector<Eigen::Vector2d> antenna(odom.size());
  for (std::size_t k = 0; k < odom.size(); ++k) antenna[k] = compose(odom[k].pose, offset).head<2>();
  auto antennaAt = [&](double t) {
    const auto it = std::lower_bound(odom.begin(), odom.end(), t, [](const Odometry& o, double s) { return o.stamp < s; });
    const std::size_t i = static_cast<std::size_t>(std::clamp<long>(it - odom.begin(), 1, static_cast<long>(odom.size()) - 1));
    const double span = odom[i].stamp - odom[i - 1].stamp;
    const double w = span > 0.0 ? std::clamp((t - odom[i - 1].stamp) / span, 0.0, 1.0) : 1.0;
    return Eigen::Vector2d((1.0 - w) * antenna[i - 1] + w * antenna[i]);
  };
  auto sampleAt = [&](double t) {
    return static_cast<std::size_t>(std::lower_bound(odom.begin(), odom.end(), t, [](const Odometry& o, double s) { return o.stamp < s; }) - odom.begin());
  };

  FloorCalibrationResult res;
  res.config = base_;
  res.polls = merged.size();
  std::vector<double> gaps;
  for (std::size_t i = 1; i < merged.size(); ++i) gaps.push_back(merged[i].stamp - merged[i - 1].stamp);
  res.poll_period = gaps.empty() ? 0.0 : quantile(gaps, 0.5);

  // Passes: a tag read in polls no more than max_missed_polls apart.
  std::vector<Pass> passes;
  std::map<std::size_t, Pass> open;
  for (std::size_t i = 0; i < merged.size(); ++i) {
    for (std::size_t tag : merged[i].tags) {
      auto it = open.find(tag);
      if (it != open.end() && i - it->second.last <= static_cast<std::size_t>(params_.max_missed_polls) + 1) {
        it->second.last = i;
        ++it->second.reads;
        continue;
      }
      if (it != open.end()) {
        passes.push_back(it->second);
        open.erase(it);
      }
      Pass p;
      p.tag = tag;
      p.first = p.last = i;
      p.reads = 1;
      open.emplace(tag, p);
    }
  }
  for (auto& kv : open) passes.push_back(kv.second);
  // A pass cut by the start or the end of the recording has lost part of its chord: its centre is not
  // the point of closest approach.
  passes.erase(std::remove_if(passes.begin(), passes.end(),
                              [&](const Pass& p) { return p.first == 0 || p.last + 1 >= merged.size(); }),
               passes.end());
  if (passes.empty()) throw std::runtime_error("FloorCalibration: no tag was read on the drive");
  for (Pass& p : passes) {
    p.t_first = merged[p.first].stamp;
    p.t_last = merged[p.last].stamp;
    p.a_first = antennaAt(p.t_first);
    p.a_last = antennaAt(p.t_last);
  }
  std::sort(passes.begin(), passes.end(), [](const Pass& a, const Pass& b) { return a.tc() < b.tc(); });
  res.passes = passes.size();
  const auto tagPos = [&](std::size_t tag) { return map_.tags()[tag].position; };

  // Detection radius: the chord (plus the poll step lost at its two ends on average) at quantile q;
  // for crossing offsets uniform on the disc the chord exceeds 2 r sqrt(1 - (1-q)²) with probability 1 - q.
  std::vector<double> chords;
  std::size_t interior_polls = 0, interior_reads = 0;
  for (const Pass& p : passes) {
    if (p.reads < 2) continue;
    interior_polls += p.last - p.first - 1;
    interior_reads += static_cast<std::size_t>(p.reads - 2);
    const double speed = p.velocity().norm();
    if (speed > 0.02) chords.push_back(p.chord() + speed * res.poll_period);
  }
  const double q = params_.radius_quantile;
  if (!base_.detection_polygon.empty()) {
    res.radius.source = "kept: the base configuration sets a detection polygon";
  } else if (static_cast<int>(chords.size()) < params_.min_samples) {
    res.radius.source = format("kept: %.0f moving passes of two or more reads (need %.0f)", static_cast<double>(chords.size()),
                               params_.min_samples);
  } else {
    const double cq = quantile(chords, q);
    res.config.detection_radius = std::clamp(cq / (2.0 * std::sqrt(1.0 - (1.0 - q) * (1.0 - q))), 0.001, 1.0);
    res.radius.fitted = true;
    res.radius.source = format("fitted: %.0f passes, chord + speed x poll period at quantile %.2f = %.4f m, / 2 sqrt(1 - %.2f^2)",
                               static_cast<double>(chords.size()), q, cq, 1.0 - q);
  }
  if (static_cast<int>(interior_polls) < params_.min_samples) {
    res.detection_probability.source = format("kept: %.0f polls inside passes (need %.0f)", static_cast<double>(interior_polls),
                                              params_.min_samples);
  } else {
    res.config.localizer.measurement.detection_probability =
        std::clamp(static_cast<double>(interior_reads) / static_cast<double>(interior_polls), 1e-6, 1.0);
    res.detection_probability.fitted = true;
    res.detection_probability.source = format("fitted: %.0f of %.0f polls between a pass's first and last read read the tag",
                                              static_cast<double>(interior_reads), static_cast<double>(interior_polls));
  }

  // Latency: the pass centre (odometry at the stamps) lies v·τ ahead of the read; opposite passes over one
  // tag differ by (v1 - v2) τ.
  {
    double num = 0.0, den = 0.0;
    for (std::size_t i = 0; i < passes.size(); ++i) {
      const Eigen::Vector2d v1 = passes[i].velocity();
      if (passes[i].reads < 2 || v1.norm() < 0.05) continue;
      for (std::size_t j = i + 1; j < passes.size() && passes[j].tc() - passes[i].tc() <= params_.max_opposite_gap; ++j) {
        if (passes[j].tag != passes[i].tag || passes[j].reads < 2) continue;
        const Eigen::Vector2d v2 = passes[j].velocity();
        if (v2.norm() < 0.05 || v1.dot(v2) / (v1.norm() * v2.norm()) > params_.opposite_cos) continue;
        const Eigen::Vector2d dv = v1 - v2;
        num += dv.dot(passes[i].centre() - passes[j].centre());
        den += dv.squaredNorm();
        ++res.opposite_pairs;
      }
    }
    const std::size_t need = static_cast<std::size_t>(std::max(1, params_.min_samples / 4));
    if (res.opposite_pairs < need) {
      res.latency.source = format("kept: %.0f pairs of opposite passes over one tag (need %.0f)",
                                  static_cast<double>(res.opposite_pairs), static_cast<double>(need));
    } else {
      const double tau = num / den;
      res.config.localizer.measurement.latency = std::clamp(tau, 0.0, 1.0);
      res.latency.fitted = true;
      res.latency.source = format("fitted: %.0f pairs of opposite passes over one tag, shift / (v1 - v2) = %.4f s",
                                  static_cast<double>(res.opposite_pairs), tau);
    }
  }

  // Straight stretches of the odometry (chord within straight_cross_track of the path, heading held).
  std::vector<Stretch> stretches;
  {
    auto crossTrack = [&](std::size_t s0, std::size_t k) {
      const Eigen::Vector2d d = antenna[k] - antenna[s0];
      const double len = d.norm();
      if (len < 1e-9) return 0.0;
      const Eigen::Vector2d n = d / len;
      double worst = 0.0;
      for (int f = 1; f < 8; ++f) {
        const std::size_t m = s0 + (k - s0) * static_cast<std::size_t>(f) / 8;
        const Eigen::Vector2d e = antenna[m] - antenna[s0];
        worst = std::max(worst, std::abs(n.x() * e.y() - n.y() * e.x()));
      }
      return worst;
    };
    std::size_t s0 = 0;
    double reach = 0.0;
    auto close = [&](std::size_t end) {
      if (end > s0 && (antenna[end] - antenna[s0]).norm() >= params_.min_stretch_length) {
        Stretch s;
        s.begin = s0;
        s.end = end;
        s.dir_odom = (antenna[end] - antenna[s0]).normalized();
        s.t_mid = 0.5 * (odom[s0].stamp + odom[end].stamp);
        stretches.push_back(s);
      }
    };
    for (std::size_t k = 1; k < odom.size(); ++k) {
      const double len = (antenna[k] - antenna[s0]).norm();
      const bool turned = std::abs(wrapAngle(odom[k].pose.z() - odom[s0].pose.z())) > params_.straight_heading;
      const bool back = len < reach - params_.straight_cross_track;
      if (turned || back || crossTrack(s0, k) > params_.straight_cross_track) {
        close(k - 1);
        s0 = k - 1;
        reach = 0.0;
        continue;
      }
      reach = std::max(reach, len);
    }
    close(odom.size() - 1);
  }
  // The passes on each stretch and the stretch's line through their tags.
  std::vector<Stretch> used;
  std::vector<Eigen::Vector2d> approach(passes.size(), Eigen::Vector2d::Zero());  // closest approach to the tag, map
  for (Stretch& s : stretches) {
    const double t0 = odom[s.begin].stamp, t1 = odom[s.end].stamp;
    std::vector<std::size_t> tags_seen;
    bool repeated = false;
    for (std::size_t i = 0; i < passes.size(); ++i) {
      if (passes[i].t_first < t0 || passes[i].t_last > t1) continue;
      if (std::find(tags_seen.begin(), tags_seen.end(), passes[i].tag) != tags_seen.end()) repeated = true;
      tags_seen.push_back(passes[i].tag);
      s.passes.push_back(i);
    }
    if (repeated || static_cast<int>(s.passes.size()) < params_.min_stretch_passes) continue;
    // The line the antenna travelled, in the map. The tags alone would bias it: along a line a few
    // degrees off a grid row, the tags read are those of the row, so their offsets from the path ramp
    // with the distance travelled and a line through them turns towards the row. Each pass's chord
    // says how far off the path its tag was, |u| = sqrt(r² - (c/2)²); the tag moved by |u| towards the
    // current line is the point of closest approach, and the line is refitted to those points.
    auto fitLine = [](const std::vector<Eigen::Vector2d>& pts, Eigen::Vector2d& mean, Eigen::Vector2d& dir, Eigen::Vector2d& var) {
      mean.setZero();
      for (const auto& q : pts) mean += q;
      mean /= static_cast<double>(pts.size());
      Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
      for (const auto& q : pts) cov += (q - mean) * (q - mean).transpose();
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
      dir = eig.eigenvectors().col(1);
      var = eig.eigenvalues();
    };
    std::vector<Eigen::Vector2d> pts;
    for (std::size_t i : s.passes) pts.push_back(tagPos(passes[i].tag));
    Eigen::Vector2d mean, n, eigenvalues;
    fitLine(pts, mean, n, eigenvalues);
    // Tags all on one grid line (a path within a few degrees of a row): the chords cannot tell the path
    // from its mirror image about that line, so the stretch's direction is unknown. Dropped.
    const double cross_sd = std::sqrt(eigenvalues(0) / static_cast<double>(pts.size()));
    if (base_.detection_polygon.empty() && cross_sd < params_.collinear_spread * res.config.detection_radius) {
      ++res.collinear_stretches;
      continue;
    }
    // (A polygon area has no such chord law: its tags stay uncorrected.)
    const double r = res.config.detection_polygon.empty() ? res.config.detection_radius : 0.0;
    for (int iteration = 0; iteration < 5; ++iteration) {
      const Eigen::Vector2d m(-n.y(), n.x());
      for (std::size_t k = 0; k < s.passes.size(); ++k) {
        const Pass& p = passes[s.passes[k]];
        const Eigen::Vector2d t = tagPos(p.tag);
        const double half = 0.5 * (p.chord() + p.velocity().norm() * res.poll_period);
        const double off = std::sqrt(std::max(0.0, r * r - half * half));
        pts[k] = t - (m.dot(t - mean) >= 0.0 ? off : -off) * m;
      }
      fitLine(pts, mean, n, eigenvalues);
    }
    if ((pts.back() - pts.front()).dot(n) < 0.0) n = -n;
    s.dir_map = n;
    for (std::size_t k = 0; k < s.passes.size(); ++k) approach[s.passes[k]] = pts[k];
    // Slope variance of a line fit: cross-track variance over the spread along the line.
    const double n_pass = static_cast<double>(s.passes.size());
    const double cross_var = eigenvalues(0) / std::max(1.0, n_pass - 2.0);
    s.direction_variance = cross_var / std::max(1e-9, eigenvalues(1));
    used.push_back(s);
  }
  res.stretches = used.size();

  // Eq. 5 with the base α, per odometry step: the variance each row predicts.
  const MecanumMotionModel base_model(base_.localizer.motion);
  std::vector<Eigen::Vector3d> step_var(odom.size(), Eigen::Vector3d::Zero());
  std::vector<double> heading(odom.size(), 0.0);
  for (std::size_t k = 1; k < odom.size(); ++k) {
    const PoseVector& a = odom[k - 1].pose;
    const PoseVector& b = odom[k].pose;
    const Eigen::Vector2d local = rotation2(a.z()).transpose() * (b.head<2>() - a.head<2>());
    const Eigen::Vector4d u(local.x(), local.y(), wrapAngle(b.z() - a.z()), 0.0);
    step_var[k] = base_model.sigma(u).array().square();
    heading[k] = a.z();
  }

  // Distance residuals along each stretch; rows x and y of α scaled to their spread.
  std::vector<Eigen::Vector3d> rows;  // (A_x, A_y, r)
  std::set<std::size_t> pair_passes;  // the passes the rows are made of
  double scale_num[2] = {0.0, 0.0}, scale_den[2] = {0.0, 0.0};
  for (const Stretch& s : used) {
    for (std::size_t a = 0; a < s.passes.size(); ++a) {
      for (std::size_t b = a + 1; b < s.passes.size(); ++b) {
        const Pass& pa = passes[s.passes[a]];
        const Pass& pb = passes[s.passes[b]];
        const double d_odom = (pb.centre() - pa.centre()).dot(s.dir_odom);
        if (d_odom < params_.min_pair_distance || d_odom > params_.max_pair_distance) continue;
        const double d_map = (approach[s.passes[b]] - approach[s.passes[a]]).dot(s.dir_map);
        double ax = 0.0, ay = 0.0;
        for (std::size_t k = sampleAt(pa.tc()) + 1; k <= sampleAt(pb.tc()) && k < odom.size(); ++k) {
          const Eigen::Vector2d n = rotation2(heading[k]).transpose() * s.dir_odom;
          ax += n.x() * n.x() * step_var[k].x();
          ay += n.y() * n.y() * step_var[k].y();
        }
        const double r = d_map - d_odom;
        rows.emplace_back(ax, ay, r);
        pair_passes.insert(s.passes[a]);
        pair_passes.insert(s.passes[b]);
        const Eigen::Vector2d n = rotation2(heading[sampleAt(pa.tc())]).transpose() * s.dir_odom;
        const int axis = std::abs(n.x()) >= std::abs(n.y()) ? 0 : 1;
        scale_num[axis] += r * d_odom;
        scale_den[axis] += d_odom * d_odom;
      }
    }
  }
  res.distance_pairs = rows.size();
  res.odometry_scale_x = scale_den[0] > 0.0 ? scale_num[0] / scale_den[0] : 0.0;
  res.odometry_scale_y = scale_den[1] > 0.0 ? scale_num[1] / scale_den[1] : 0.0;
  {
    // A row is excited by the pairs whose predicted variance it dominates.
    int excited[2] = {0, 0};
    for (const auto& r : rows) {
      if (r(0) > r(1)) ++excited[0]; else if (r(1) > r(0)) ++excited[1];
    }
    std::vector<int> cols;
    for (int j = 0; j < 2; ++j) {
      if (excited[j] >= params_.min_samples) cols.push_back(j);
    }
    const char* names[2] = {"x", "y"};
    FloorCalibrationValue* values[2] = {&res.alpha_x, &res.alpha_y};
    double* scales[2] = {&res.row_scale_x, &res.row_scale_y};
    for (int j = 0; j < 2; ++j) {
      if (excited[j] < params_.min_samples) {
        values[j]->source = "kept: " + std::to_string(excited[j]) + " distance pairs along " + names[j] + " (need " +
                            std::to_string(params_.min_samples) + ")";
      }
    }
    if (!cols.empty()) {
      // Unknowns: k² of each excited row and the pass centres' own noise (an intercept). A row that is
      // not excited contributes its base prediction.
      Eigen::MatrixXd a(static_cast<long>(rows.size()), static_cast<long>(cols.size()) + 1);
      Eigen::VectorXd b(static_cast<long>(rows.size()));
      for (std::size_t i = 0; i < rows.size(); ++i) {
        double known = 0.0;
        for (int j = 0; j < 2; ++j) {
          if (std::find(cols.begin(), cols.end(), j) == cols.end()) known += rows[i](j);
        }
        for (std::size_t c = 0; c < cols.size(); ++c) a(static_cast<long>(i), static_cast<long>(c)) = rows[i](cols[c]);
        a(static_cast<long>(i), static_cast<long>(cols.size())) = 1.0;
        b(static_cast<long>(i)) = rows[i](2) * rows[i](2) - known;
      }
      const Regression reg = regress(a, b, pair_passes.size());
      res.detection_noise_sd = std::sqrt(std::max(0.0, reg.x(static_cast<long>(cols.size())) / 2.0));
      for (std::size_t c = 0; c < cols.size(); ++c) {
        const int j = cols[c];
        bool resolved = false;
        *scales[j] = rowScale(reg.x(static_cast<long>(c)), reg.se(static_cast<long>(c)), resolved);
        res.config.localizer.motion.alpha.row(j) = base_.localizer.motion.alpha.row(j) * *scales[j];
        values[j]->fitted = true;
        values[j]->source = format(resolved ? "fitted: %.0f distance pairs on straight stretches, row scaled by %.3f (k^2 = %.3g +- %.2g)"
                                            : "bounded: %.0f distance pairs, odometry error not resolved above the pass noise; row scaled by the 95 %% bound %.3f (k^2 = %.3g +- %.2g)",
                                   excited[j], *scales[j], reg.x(static_cast<long>(c)), reg.se(static_cast<long>(c)));
      }
    }
  }

  // Angles between stretches (up to three apart): the heading the odometry lost between them.
  {
    std::vector<Eigen::Vector3d> arows;  // (A_θ, direction variance, e)
    for (std::size_t i = 0; i < used.size(); ++i) {
      for (std::size_t j = i + 1; j < used.size() && j <= i + 3; ++j) {
        // Two stretches over the same tags (a line driven forwards and back) share their line fit's error,
        // which cancels in their angle: such a pair would say nothing about either's noise.
        bool shared = false;
        for (std::size_t a : used[i].passes) {
          for (std::size_t b : used[j].passes) shared = shared || passes[a].tag == passes[b].tag;
        }
        if (shared) continue;
        const double map_angle = std::atan2(used[i].dir_map.x() * used[j].dir_map.y() - used[i].dir_map.y() * used[j].dir_map.x(),
                                            used[i].dir_map.dot(used[j].dir_map));
        const double odom_angle = std::atan2(used[i].dir_odom.x() * used[j].dir_odom.y() - used[i].dir_odom.y() * used[j].dir_odom.x(),
                                             used[i].dir_odom.dot(used[j].dir_odom));
        double at = 0.0;
        for (std::size_t k = sampleAt(used[i].t_mid) + 1; k <= sampleAt(used[j].t_mid) && k < odom.size(); ++k) at += step_var[k].z();
        arows.emplace_back(at, used[i].direction_variance + used[j].direction_variance, wrapAngle(map_angle - odom_angle));
      }
    }
    res.angle_pairs = arows.size();
    if (static_cast<int>(arows.size()) < params_.min_samples) {
      res.alpha_theta.source = format("kept: %.0f pairs of straight stretches with %.0f or more passes (need %.0f)",
                                      static_cast<double>(arows.size()), params_.min_stretch_passes, params_.min_samples);
    } else {
      Eigen::MatrixXd a(static_cast<long>(arows.size()), 2);
      Eigen::VectorXd b(static_cast<long>(arows.size()));
      for (std::size_t i = 0; i < arows.size(); ++i) {
        a(static_cast<long>(i), 0) = arows[i](0);
        a(static_cast<long>(i), 1) = arows[i](1);
        b(static_cast<long>(i)) = arows[i](2) * arows[i](2);
      }
      const Regression reg = regress(a, b, used.size());
      bool resolved = false;
      res.row_scale_theta = rowScale(reg.x(0), reg.se(0), resolved);
      res.config.localizer.motion.alpha.row(2) = base_.localizer.motion.alpha.row(2) * res.row_scale_theta;
      res.alpha_theta.fitted = true;
      res.alpha_theta.source = format(resolved ? "fitted: %.0f pairs of straight stretches, row scaled by %.3f (k^2 = %.3g +- %.2g)"
                                               : "bounded: %.0f pairs of straight stretches, heading drift not resolved above the line fits' noise; row scaled by the 95 %% bound %.3f (k^2 = %.3g +- %.2g)",
                                      static_cast<double>(arows.size()), res.row_scale_theta, reg.x(0), reg.se(0));
    }
  }
  return res;
}

std::string FloorCalibrationResult::yaml(const std::string& drive_name) const {
  std::ostringstream out;
  out.precision(6);
  out << "# Floor localizer noise fitted to the calibration drive " << drive_name << " by calibrate_floor\n"
      << "# (raw statistics of the drive's passes over the floor tags; no ground truth, no estimator).\n"
      << "# Load it on top of the base parameters: localize_floor [--config <base>] --calibration <this file>,\n"
      << "# or floor_localizer.launch calibration_file:=<this file>.\n";
  out << "detection_radius: " << config.detection_radius << "   # m; " << radius.source << "\n";
  out << "detection_probability: " << config.localizer.measurement.detection_probability << "   # " << detection_probability.source << "\n";
  out << "latency: " << config.localizer.measurement.latency << "   # s; " << latency.source << "\n";
  out << "# rows sigma_x: " << alpha_x.source << "\n# rows sigma_y: " << alpha_y.source << "\n# rows sigma_theta: " << alpha_theta.source << "\n";
  out << "motion_alpha: [";
  const auto& al = config.localizer.motion.alpha;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) out << al(r, c) << (r == 2 && c == 3 ? "" : ", ");
  }
  out << "]\n";
  return out.str();
}

std::string FloorCalibrationResult::summary() const {
  std::ostringstream out;
  out.precision(4);
  out << polls << " polls (median period " << poll_period << " s), " << passes << " passes, " << stretches
      << " straight stretches (" << collinear_stretches << " more dropped: tags on one grid line), " << distance_pairs << " distance pairs, " << angle_pairs << " angle pairs, "
      << opposite_pairs << " opposite pass pairs\n"
      << "  detection_radius " << config.detection_radius << " m: " << radius.source << "\n"
      << "  detection_probability " << config.localizer.measurement.detection_probability << ": " << detection_probability.source << "\n"
      << "  latency " << config.localizer.measurement.latency << " s: " << latency.source << "\n"
      << "  alpha row x: " << alpha_x.source << "\n  alpha row y: " << alpha_y.source << "\n  alpha row theta: " << alpha_theta.source << "\n"
      << "  systematic odometry scale (residual per metre): x " << odometry_scale_x << ", y " << odometry_scale_y
      << "; pass-centre noise " << detection_noise_sd << " m\n";
  return out.str();
}

}  // namespace rfid_floor_localizer
