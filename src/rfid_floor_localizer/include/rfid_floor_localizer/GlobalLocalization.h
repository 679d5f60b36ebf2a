// Global localization from the first two detected tags (Heß & Röhrig, Sect. 6: estimation starts right
// after the second tag). The odometry poses at the detections give where the antenna went in the odom
// frame; the two tags give where it was in the map frame. The heading is the direction between the two
// tags against the direction of the antenna's odometry displacement between the detections, the position
// puts the detected area's mean on the second tag.
//
// The robot crosses a tag's area over several polls: the first tag's antenna position is the mean over
// all its consecutive detections (the closest approach on a straight pass), the second tag's is its first
// detection, moved ahead along the motion by the mean depth at which a pass enters the area, so that
// estimation starts at once.
#pragma once

#include <Eigen/Core>
#include <string>

#include "rfid_core/ParameterTable.h"
#include "rfid_floor_localizer/FloorMeasurementModel.h"
#include "rfid_core/Pose2.h"

namespace rfid_floor_localizer {

using rfid_core::compose;
using rfid_core::inverse;
using rfid_core::PoseVector;
using rfid_core::rotation2;
using rfid_core::wrapAngle;

struct GlobalLocalizationParams {
  // Shortest odometry baseline between the two detections (m) that fixes the heading; a shorter one
  // starts over with the second tag as the first. Along a grid line the baseline from one tag's centre to
  // the next tag's first detection is only pitch − R = 0.15 m.
  double min_baseline = 0.1;
  void addParameters(rfid_core::ParameterTable& table);
  void validate() const;
};

class GlobalLocalization {
 public:
  GlobalLocalization(const FloorMeasurementModel& measurement, const GlobalLocalizationParams& params = {});

  // One poll with a known tag, with the robot's odometry pose (odom frame) at the poll. Returns true when
  // this detection completed the localization.
  bool addDetection(const std::string& uid, const Eigen::Vector2d& tag_position, const PoseVector& odom_pose);
  // A poll without a tag: ends the current run of detections of the first tag.
  void addNoTag();
  void reset();

  bool localized() const { return localized_; }
  // Valid once localized(): map -> odom, and the robot pose in the map at the completing detection.
  const PoseVector& mapFromOdom() const { return map_from_odom_; }
  const PoseVector& pose() const { return pose_; }
  // Covariance of pose(): the area's Σ + R on the position, the resulting heading uncertainty.
  const Eigen::Matrix3d& covariance() const { return covariance_; }
  // Baseline (m) the heading came from.
  double baseline() const { return baseline_; }

 private:
  FloorMeasurementModel measurement_;
  GlobalLocalizationParams params_;
  std::string first_uid_;
  Eigen::Vector2d first_tag_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d first_sum_ = Eigen::Vector2d::Zero();  // sum of odom-frame tag positions seen by the antenna
  int first_count_ = 0;
  bool first_run_open_ = false;
  bool localized_ = false;
  PoseVector map_from_odom_ = PoseVector::Zero();
  PoseVector pose_ = PoseVector::Zero();
  Eigen::Matrix3d covariance_ = Eigen::Matrix3d::Identity();
  double baseline_ = 0.0;
};

}  // namespace rfid_floor_localizer
