// PoseLog: the two file formats, interpolation and refusals, and a scenario that drives a recorded route.
#include "rfid_core/ConfigError.h"
#include "rfid_sim_reader/PoseLog.h"
#include "rfid_sim_reader/Scenario.h"
#include "rfid_sim_reader/Simulation.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

using namespace rfid_sim_reader;

namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string refusal(const std::string& text) {
  try {
    PoseLog::load(writeTemp("poses_under_test.csv", text));
  } catch (const rfid_core::ConfigError& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST(PoseLog, ReadsCsvAndTumAndInterpolates) {
  const PoseLog csv = PoseLog::load(writeTemp("p.csv", "time,x,y,yaw\n10,0,0,3.0\n12,2,4,-3.0\n"));
  ASSERT_EQ(csv.poses().size(), 2u);
  const Pose2 mid = csv.at(11.0);
  EXPECT_NEAR(mid.x, 1.0, 1e-12);
  EXPECT_NEAR(mid.y, 2.0, 1e-12);
  // 3.0 -> -3.0 the short way round (through pi): halfway is pi.
  EXPECT_NEAR(std::fabs(mid.theta), M_PI, 1e-12);
  EXPECT_NEAR(csv.at(5.0).x, 0.0, 1e-12);   // held before the first pose
  EXPECT_NEAR(csv.at(99.0).y, 4.0, 1e-12);  // and after the last
  // TUM: yaw from the quaternion (90 deg about z).
  const PoseLog tum = PoseLog::load(writeTemp("p.tum", "# t x y z qx qy qz qw\n1 0 0 0 0 0 0 1\n2 1 0 0 0 0 0.70710678 0.70710678\n"));
  EXPECT_NEAR(tum.poses()[1].pose.theta, M_PI / 2, 1e-6);
}

TEST(PoseLog, RefusesBadFilesNamingTheLine) {
  EXPECT_NE(refusal("time,x,y,yaw\n1,0,0,0\n1,1,0,0\n").find(":3: time 1 is not later than the previous pose's (line 2)"), std::string::npos);
  EXPECT_NE(refusal("1,0,0\n2,0,0\n").find(":1: 3 columns, expected 4"), std::string::npos);
  EXPECT_NE(refusal("1,0,nan,0\n2,0,0,0\n").find(":1: y 'nan' is not a number"), std::string::npos);
  EXPECT_NE(refusal("1,0,0,0\n").find("at least 2 poses"), std::string::npos);
}

TEST(PoseLog, ScenarioDrivesTheRecordedRoute) {
  // A straight 2 m route in 10 s: the simulated truth follows it and the run ends with the log.
  const std::string log = writeTemp("route.csv", "time,x,y,yaw\n100,1,1,0\n110,3,1,0\n");
  const std::string scenario = writeTemp("route_scenario.yaml",
                                         "name: route\nrobot:\n  drive: differential\n  odom_rate: 20\n"
                                         "path:\n  pose_log: " + log + "\nuhf_reader:\n  preset: thingmagic_m6e\n"
                                         "  antennas:\n    - {frame: a, xyz: [0, 0, 0], rpy: [0, 0, 0]}\n");
  const Scenario s = loadScenario(scenario);
  EXPECT_NEAR(s.start_time, 100.0, 1e-12);  // the log's own time
  EXPECT_NEAR(s.start.x, 1.0, 1e-12);
  World w;
  w.name = "empty";
  Simulation sim(w, s, 1);
  struct Sink : SimulationSink {
    std::vector<OdometrySample> odom;
    void odometry(const OdometrySample& o) override { odom.push_back(o); }
  } sink;
  const SimulationSummary sum = sim.run(sink);
  EXPECT_NEAR(sum.distance, 2.0, 1e-9);
  EXPECT_NEAR(sum.final_truth.x, 3.0, 1e-9);
  // At t = 105 s the robot is halfway.
  for (const auto& o : sink.odom) {
    if (std::fabs(o.stamp - 105.0) < 1e-6) {
      EXPECT_NEAR(o.truth.x, 2.0, 1e-9);
    }
  }
  EXPECT_LT(sum.end, 112.0);
  // A start pose contradicts the log.
  const std::string both = writeTemp("route_both.yaml",
                                     "name: route\nrobot:\n  drive: differential\n  start: [0, 0, 0]\n"
                                     "path:\n  pose_log: " + log + "\nuhf_reader:\n  preset: thingmagic_m6e\n"
                                     "  antennas:\n    - {frame: a, xyz: [0, 0, 0], rpy: [0, 0, 0]}\n");
  EXPECT_THROW(loadScenario(both), rfid_core::ConfigError);
}
