// The detection area of an HF floor antenna (Heß & Röhrig, Sect. 4.2): the set of tag positions, in the
// antenna frame projected on the floor, at which the reader detects a tag. A detection says "the tag lies
// in the area", so the filters use the area's first and second moments as measurement mean and covariance.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace rfid_sensor_model {

class DetectionArea {
 public:
  // Circle of radius `radius` (m) centred on the antenna.
  static DetectionArea circle(double radius);
  // Simple polygon (counter-clockwise or clockwise vertices, antenna frame, m); throws on < 3 vertices.
  static DetectionArea polygon(std::vector<Eigen::Vector2d> vertices);

  bool contains(const Eigen::Vector2d& p) const;
  // Mean of a uniform distribution over the area (m).
  const Eigen::Vector2d& mean() const { return mean_; }
  // Covariance of a uniform distribution over the area (m^2); R^2/4 * I for a circle.
  const Eigen::Matrix2d& covariance() const { return covariance_; }
  double area() const { return area_; }
  // Largest distance from the antenna origin to a point of the area (m).
  double boundingRadius() const { return bounding_radius_; }
  // Signed distance from p to the boundary (negative inside), m: lets filters build smooth likelihoods.
  double signedDistance(const Eigen::Vector2d& p) const;
  bool isCircle() const { return is_circle_; }
  double radius() const { return radius_; }
  const std::vector<Eigen::Vector2d>& vertices() const { return vertices_; }

 private:
  // Moments by numerical integration over a fine grid (the same code for circles and polygons, so that the
  // closed form R^2/4 of the circle checks the integration).
  void integrateMoments(int samples_per_axis);

  bool is_circle_ = true;
  double radius_ = 0.1;
  std::vector<Eigen::Vector2d> vertices_;
  Eigen::Vector2d mean_ = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance_ = Eigen::Matrix2d::Zero();
  double area_ = 0.0;
  double bounding_radius_ = 0.0;
};

}  // namespace rfid_sensor_model
