// A tiny stand-in for the simulator, for the unit tests only: a robot drives a polyline over a tag grid,
// its odometry has a scale error and a heading drift of its own (not the estimators' noise model), and a
// reader polls every few steps, seeing a tag when the true antenna is within `radius` of it.
#pragma once

#include <vector>

#include "rfid_floor_localizer/FloorMap.h"
#include "rfid_core/Pose2.h"

namespace rfid_floor_localizer {

using rfid_core::compose;
using rfid_core::inverse;
using rfid_core::PoseVector;
using rfid_core::rotation2;
using rfid_core::wrapAngle;
namespace test {

struct SyntheticSample {
  double stamp;
  PoseVector truth;           // map frame
  PoseVector odom;            // odom frame
  bool polled;
  std::vector<std::string> uids;
};

struct SyntheticRunSpec {
  std::vector<Eigen::Vector2d> waypoints;  // map frame; the robot keeps its heading, Mecanum-style
  double heading = 0.0;                    // rad, constant
  double speed = 0.3;                      // m/s
  double rate = 100.0;                     // odometry Hz
  int poll_every = 4;                      // odometry steps per reader poll
  double radius = 0.1;                     // detection radius, m
  double odom_scale = 1.02;                // odometry reports 2 % more distance than driven
  double odom_heading_drift = 0.02;        // rad of heading error per metre driven
};

inline std::vector<SyntheticSample> syntheticRun(const FloorMap& map, const SyntheticRunSpec& spec) {
  std::vector<SyntheticSample> out;
  const double ds = spec.speed / spec.rate;
  PoseVector truth(spec.waypoints.front().x(), spec.waypoints.front().y(), spec.heading);
  PoseVector odom = PoseVector::Zero();
  double t = 0.0;
  int k = 0;
  for (std::size_t w = 1; w < spec.waypoints.size(); ++w) {
    const Eigen::Vector2d seg = spec.waypoints[w] - spec.waypoints[w - 1];
    const int n = static_cast<int>(seg.norm() / ds);
    const Eigen::Vector2d step = seg / n;
    for (int i = 0; i < n; ++i, ++k) {
      // True increment in the robot frame, corrupted the odometry's own way.
      const Eigen::Vector2d local = rotation2(truth.z()).transpose() * step;
      truth.head<2>() += step;
      t += 1.0 / spec.rate;
      const Eigen::Vector2d measured = spec.odom_scale * local;
      const double drift = spec.odom_heading_drift * local.norm();
      odom.head<2>() += rotation2(odom.z() + 0.5 * drift) * measured;
      odom.z() = wrapAngle(odom.z() + drift);
      SyntheticSample s{t, truth, odom, k % spec.poll_every == 0, {}};
      if (s.polled) {
        map.forEachTagNear(truth.head<2>(), spec.radius, [&](const FloorTag& tag) {
          if ((tag.position - truth.head<2>()).norm() <= spec.radius) s.uids.push_back(tag.uid);
        });
      }
      out.push_back(s);
    }
  }
  return out;
}

}  // namespace test
}  // namespace rfid_floor_localizer
