#include "rfid_sensor_model/DetectionArea.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rfid_sensor_model {

DetectionArea DetectionArea::circle(double radius) {
  if (!(radius > 0.0) || !std::isfinite(radius)) {
    throw std::invalid_argument("DetectionArea::circle: radius must be finite and > 0, got " +
                                std::to_string(radius));
  }
  DetectionArea a;
  a.is_circle_ = true;
  a.radius_ = radius;
  a.bounding_radius_ = radius;
  a.integrateMoments(801);
  return a;
}

DetectionArea DetectionArea::polygon(std::vector<Eigen::Vector2d> vertices) {
  if (vertices.size() < 3) {
    throw std::invalid_argument("DetectionArea::polygon: needs at least 3 vertices, got " +
                                std::to_string(vertices.size()));
  }
  DetectionArea a;
  a.is_circle_ = false;
  a.vertices_ = std::move(vertices);
  a.bounding_radius_ = 0.0;
  for (const auto& v : a.vertices_) {
    if (!v.allFinite()) throw std::invalid_argument("DetectionArea::polygon: non-finite vertex");
    a.bounding_radius_ = std::max(a.bounding_radius_, v.norm());
  }
  a.integrateMoments(801);
  if (!(a.area_ > 0.0)) throw std::invalid_argument("DetectionArea::polygon: polygon has zero area");
  return a;
}

bool DetectionArea::contains(const Eigen::Vector2d& p) const {
  if (is_circle_) return p.squaredNorm() <= radius_ * radius_;
  // Even-odd rule.
  bool inside = false;
  const std::size_t n = vertices_.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = vertices_[i];
    const Eigen::Vector2d& b = vertices_[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

double DetectionArea::signedDistance(const Eigen::Vector2d& p) const {
  if (is_circle_) return p.norm() - radius_;
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = vertices_.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d ab = vertices_[i] - vertices_[j];
    const double t = std::clamp((p - vertices_[j]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (vertices_[j] + t * ab - p).norm());
  }
  return contains(p) ? -best : best;
}

void DetectionArea::integrateMoments(int samples_per_axis) {
  // Midpoint rule over the area's bounding box; accurate to O(h) on curved or slanted boundaries, which
  // the circle's closed form pins down in the tests.
  Eigen::Vector2d lo(-radius_, -radius_), hi(radius_, radius_);
  if (!is_circle_) {
    lo = hi = vertices_.front();
    for (const auto& v : vertices_) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
  }
  const Eigen::Vector2d h = (hi - lo) / samples_per_axis;
  double mass = 0.0;
  Eigen::Vector2d first = Eigen::Vector2d::Zero();
  Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
  for (int i = 0; i < samples_per_axis; ++i) {
    for (int j = 0; j < samples_per_axis; ++j) {
      const Eigen::Vector2d p(lo.x() + (i + 0.5) * h.x(), lo.y() + (j + 0.5) * h.y());
      if (!contains(p)) continue;
      mass += 1.0;
      first += p;
      second += p * p.transpose();
    }
  }
  area_ = mass * h.x() * h.y();
  if (mass == 0.0) return;
  mean_ = first / mass;
  covariance_ = second / mass - mean_ * mean_.transpose();
}

}  // namespace rfid_sensor_model
