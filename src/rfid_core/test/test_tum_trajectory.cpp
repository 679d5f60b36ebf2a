#include <gtest/gtest.h>

#include <cmath>

#include "rfid_core/TestTempDir.h"
#include "rfid_core/TumTrajectory.h"

using namespace rfid_core;
using rfid_core_test::tempPath;
using rfid_core_test::writeText;

namespace {
StampedPose pose(double t, double x, double y, double yaw) {
  StampedPose p;
  p.stamp = t;
  p.position = {x, y, 0.0};
  p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return p;
}
}  // namespace

TEST(TumTrajectory, WriteReadRoundTrip) {
  const std::vector<StampedPose> poses{pose(10.0, 0.0, 0.0, 0.0), pose(10.5, 1.0, -2.0, 1.0),
                                       pose(11.0, 3.25, 4.5, -2.5)};
  const std::string path = tempPath("traj.tum");
  writeTum(path, poses);
  const auto read = readTum(path);
  ASSERT_EQ(read.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(read[i].stamp, poses[i].stamp, 1e-9);
    EXPECT_NEAR((read[i].position - poses[i].position).norm(), 0.0, 1e-6);
    EXPECT_NEAR(read[i].yaw(), poses[i].yaw(), 1e-8);
  }
  EXPECT_NEAR(read[2].yaw(), -2.5, 1e-8);
}

TEST(TumTrajectory, InterpolatesPositionAndHeading) {
  const std::vector<StampedPose> poses{pose(0.0, 0.0, 0.0, 0.2), pose(2.0, 2.0, 4.0, 0.6)};
  StampedPose p;
  ASSERT_TRUE(interpolatePose(poses, 0.5, p));
  EXPECT_NEAR(p.position.x(), 0.5, 1e-12);
  EXPECT_NEAR(p.position.y(), 1.0, 1e-12);
  EXPECT_NEAR(p.yaw(), 0.3, 1e-12);  // slerp about one axis is linear in the angle
  ASSERT_TRUE(interpolatePose(poses, 2.0, p));
  EXPECT_NEAR(p.position.x(), 2.0, 1e-12);
  EXPECT_FALSE(interpolatePose(poses, -0.1, p));
  EXPECT_FALSE(interpolatePose(poses, 2.1, p));
  EXPECT_FALSE(interpolatePose({}, 0.0, p));
}

TEST(TumTrajectory, ReadsCommentsAndRefusesMalformedLines) {
  const std::string path = tempPath("bad.tum");
  writeText(path, "# header\n\n1 0 0 0 0 0 0 1\n2 1 0 0 0 0 0\n");
  try {
    readTum(path);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":4:"), std::string::npos) << e.what();
  }
  writeText(path, "1 0 0 0 0 0 0 1\n2 nan 0 0 0 0 0 1\n");
  EXPECT_THROW(readTum(path), std::runtime_error);
  writeText(path, "2 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n");
  EXPECT_THROW(readTum(path), std::runtime_error);
  writeText(path, "1 0 0 0 0 0 0 2\n");
  EXPECT_THROW(readTum(path), std::runtime_error);
  writeText(path, "# only\n1 0 0 0 0 0 0 1 # trailing\n");
  EXPECT_THROW(readTum(path), std::runtime_error);
  writeText(path, "# only a comment\n 3 1 2 3 0 0 0 1\n");
  ASSERT_EQ(readTum(path).size(), 1u);
  EXPECT_THROW(readTum(tempPath("missing.tum")), std::runtime_error);
}

TEST(TumTrajectory, RefusalsNameFileLineAndProblem) {
  const std::string path = tempPath("bad2.tum");
  auto error = [&](const std::string& text) -> std::string {
    writeText(path, text);
    try {
      readTum(path);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  };
  const std::string fewer = ": expected 8 numbers 't x y z qx qy qz qw', got fewer or a non-number";
  EXPECT_EQ(error("1 0 0 0 0 0 0 1\n2 0 0 0 0 0"), path + ":2" + fewer);  // truncated last line
  EXPECT_EQ(error("1 0 0 x 0 0 0 1\n"), path + ":1" + fewer);
  EXPECT_EQ(error("1 0 0 0 0 0 0 1 5\n"), path + ":1: extra text '5' after 8 numbers");
  EXPECT_EQ(error("1 0 1e999 0 0 0 0 1\n"), path + ":1" + fewer);  // out of range: not a double
  EXPECT_EQ(error("1 0 0 0 0 0 0.5 0.5\n"), path + ":1: quaternion is not normalized (norm 0.707107)");
  EXPECT_EQ(error("2 0 0 0 0 0 0 1\n# c\n1.5 0 0 0 0 0 0 1\n"),
            path + ":3: stamp 1.500000 is earlier than the previous line's");
  EXPECT_EQ(error(""), path + ": no poses (empty file or only comments)");
  EXPECT_EQ(error("# t x y z qx qy qz qw\n"), path + ": no poses (empty file or only comments)");
}
