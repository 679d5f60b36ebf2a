#include "rfid_floor_localizer/GlobalLocalization.h"

#include <cmath>
#include <stdexcept>

namespace rfid_floor_localizer {

void GlobalLocalizationParams::addParameters(rfid_core::ParameterTable& t) {
  t.add("min_baseline", min_baseline, 1e-3, 100.0, "m; shortest odometry baseline between the two detections of the global localization");
}

void GlobalLocalizationParams::validate() const {
  GlobalLocalizationParams copy = *this;
  rfid_core::ParameterTable t("global localization");
  copy.addParameters(t);
  t.validate();
}

GlobalLocalization::GlobalLocalization(const FloorMeasurementModel& measurement,
                                       const GlobalLocalizationParams& params)
    : measurement_(measurement), params_(params) {
  params_.validate();
}

void GlobalLocalization::reset() {
  first_uid_.clear();
  first_count_ = 0;
  first_sum_.setZero();
  first_run_open_ = false;
  localized_ = false;
}

void GlobalLocalization::addNoTag() { first_run_open_ = false; }

bool GlobalLocalization::addDetection(const std::string& uid, const Eigen::Vector2d& tag_position,
                                      const PoseVector& odom_pose) {
  if (localized_) return false;
  // Where the detected area's mean lies in the odom frame: the tag is there, as far as odometry knows.
  const PoseVector antenna = measurement_.antennaPose(odom_pose);
  const Eigen::Vector2d seen = antenna.head<2>() + rotation2(antenna.z()) * measurement_.areaMean();
  if (first_count_ == 0 || (uid == first_uid_ && first_run_open_)) {
    if (first_count_ == 0) {
      first_uid_ = uid;
      first_tag_ = tag_position;
    }
    first_sum_ += seen;
    ++first_count_;
    first_run_open_ = true;
    return false;
  }
  const Eigen::Vector2d first_seen = first_sum_ / first_count_;
  const double baseline = (seen - first_seen).norm();
  const double tag_distance = (tag_position - first_tag_).norm();
  if (uid == first_uid_ || baseline < params_.min_baseline || tag_distance < params_.min_baseline) {
    // Back on the first tag, or too close to tell a direction: start over from this detection.
    first_uid_ = uid;
    first_tag_ = tag_position;
    first_sum_ = seen;
    first_count_ = 1;
    first_run_open_ = true;
    return false;
  }
  const Eigen::Vector2d dt = tag_position - first_tag_, ds = seen - first_seen;
  const double rotation = wrapAngle(std::atan2(dt.y(), dt.x()) - std::atan2(ds.y(), ds.x()));
  // The second tag is seen on entering its area, so it lies ahead of the antenna: for a straight pass at a
  // uniformly distributed lateral offset through a disc of radius R, on average by π R / 4 along the
  // motion (≈ the baseline direction). Shifting along the baseline leaves the heading as it is.
  const double entry_depth = 0.25 * M_PI * std::sqrt(measurement_.area().area() / M_PI);
  const Eigen::Vector2d seen_tag = seen + entry_depth * ds.normalized();
  const Eigen::Vector2d translation = tag_position - rotation2(rotation) * seen_tag;
  map_from_odom_ = PoseVector(translation.x(), translation.y(), rotation);
  pose_ = compose(map_from_odom_, odom_pose);
  baseline_ = baseline;

  // Position: the area's spread about the entry estimate plus R. Heading: both ends of the tag-to-tag
  // direction are uncertain by that spread across it.
  const Eigen::Matrix2d position_cov = measurement_.areaCovariance() + measurement_.noiseCovariance(0.0);
  const double heading_var = 2.0 * 0.5 * position_cov.trace() / (tag_distance * tag_distance);
  covariance_.setZero();
  covariance_.topLeftCorner<2, 2>() = position_cov;
  covariance_(2, 2) = heading_var;
  localized_ = true;
  return true;
}

}  // namespace rfid_floor_localizer
