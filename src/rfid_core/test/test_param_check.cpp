#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cmath>

#include "rfid_core/ros/ParamCheck.h"

using namespace rfid_core;

TEST(ParamCheck, DefaultsRangesTypesAndChoices) {
  ros::NodeHandle nh("~");
  nh.setParam("particles", 500);
  nh.setParam("bad_particles", -5);
  nh.setParam("rate", 2.5);
  nh.setParam("rate_as_string", std::string("fast"));
  nh.setParam("mode", std::string("combined"));
  EXPECT_EQ(readParam<int>(nh, "particles", 1000, 1, 100000), 500);
  EXPECT_EQ(readParam<int>(nh, "unset", 1000, 1, 100000), 1000);
  EXPECT_DOUBLE_EQ(readParam<double>(nh, "rate", 1.0, 0.0, 10.0), 2.5);
  try {
    readParam<int>(nh, "bad_particles", 1000, 1, 100000);
    FAIL() << "no exception";
  } catch (const ParamError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(nh.resolveName("bad_particles")), std::string::npos) << what;
    EXPECT_NE(what.find("[1, 100000]"), std::string::npos) << what;
  }
  EXPECT_THROW(readParam<double>(nh, "rate_as_string", 1.0), ParamError);
  EXPECT_THROW(readParam<double>(nh, "unset", NAN, 0.0, 1.0), ParamError);  // a bad default is caught too
  EXPECT_EQ(readParamChoice(nh, "mode", "detection", {"detection", "combined"}), "combined");
  EXPECT_THROW(readParamChoice(nh, "mode", "detection", {"detection", "rss"}), ParamError);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_param_check");
  return RUN_ALL_TESTS();
}
