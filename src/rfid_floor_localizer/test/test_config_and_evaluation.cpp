#include <gtest/gtest.h>


#include "rfid_floor_localizer/FloorLocalizerConfig.h"
#include "rfid_floor_localizer/PoseEvaluation.h"

using namespace rfid_floor_localizer;

namespace {
rfid_core::StampedPose at(double t, double x, double y, double yaw) {
  rfid_core::StampedPose p;
  p.stamp = t;
  p.position = Eigen::Vector3d(x, y, 0);
  p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return p;
}
}  // namespace

TEST(PoseEvaluation, ErrorsAgainstInterpolatedTruthWithoutAlignment) {
  const std::vector<rfid_core::StampedPose> truth = {at(0.0, 0, 0, 0), at(1.0, 1, 0, 0.2)};
  // At t = 0.5 the truth is (0.5, 0, 0.1): the estimate is 3-4-5 off and 0.1 rad off in heading.
  const std::vector<rfid_core::StampedPose> est = {at(0.5, 0.8, 0.4, 0.2), at(1.0, 1, 0, 0.2),
                                                           at(2.0, 1, 0, 0)};
  const PoseEvaluation ev = evaluatePoses(est, truth);
  ASSERT_EQ(ev.samples.size(), 2u);
  EXPECT_EQ(ev.outside_truth, 1u);
  EXPECT_NEAR(ev.samples[0].position, 0.5, 1e-9);
  EXPECT_NEAR(ev.samples[0].heading, 0.1, 1e-9);
  EXPECT_NEAR(ev.samples[1].position, 0.0, 1e-12);
  EXPECT_NEAR(ev.position.mean(), 0.25, 1e-9);
  // Heading errors wrap: 179° against −179° is 2°.
  const PoseEvaluation w = evaluatePoses({at(0.5, 0, 0, M_PI - 0.0175)}, {at(0, 0, 0, -M_PI + 0.0175), at(1, 0, 0, -M_PI + 0.0175)});
  EXPECT_NEAR(w.samples[0].heading, 0.035, 1e-6);
}
