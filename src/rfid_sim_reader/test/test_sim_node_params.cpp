// The sim nodes' parameter checks: rfid_core::readParam on the parameter server, and each node started with a bad
// parameter stops with exit code 2 and a message naming the parameter and the allowed range.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cstdio>
#include <string>

#include "rfid_core/TestNodeRun.h"
#include "rfid_core/ros/ParamCheck.h"



using rfid_core_test::NodeRun;
using rfid_core_test::runNode;

TEST(NodeParams, TypesRangesAndRequiredNames) {
  ros::NodeHandle pnh("~");
  pnh.setParam("seed", 7);
  pnh.setParam("bad_seed", -1);
  pnh.setParam("seed_as_text", std::string("seven"));
  pnh.setParam("empty_world", std::string(""));
  EXPECT_EQ(rfid_core::readParam<int>(pnh, "seed", 0, 0, 100), 7);
  EXPECT_EQ(rfid_core::readParam<int>(pnh, "unset", 3, 0, 100), 3);
  try {
    rfid_core::readParam<int>(pnh, "bad_seed", 0, 0, 100);
    FAIL() << "no exception";
  } catch (const rfid_core::ParamError& e) {
    EXPECT_EQ(std::string(e.what()), "parameter " + pnh.resolveName("bad_seed") +
                                         ": value -1 is outside the allowed range [0, 100]");
  }
  EXPECT_THROW(rfid_core::readParam<int>(pnh, "seed_as_text", 0, 0, 100), rfid_core::ParamError);
  EXPECT_THROW(rfid_core::readParam<bool>(pnh, "seed_as_text", false), rfid_core::ParamError);
  EXPECT_THROW(rfid_core::readParamName(pnh, "missing", true, "", "a scenario"), rfid_core::ParamError);
  EXPECT_THROW(rfid_core::readParamName(pnh, "empty_world", false, "liu_lab", "a world"), rfid_core::ParamError);
  EXPECT_EQ(rfid_core::readParamName(pnh, "missing", false, "liu_lab", "a world"), "liu_lab");
}

TEST(SimNodes, RefuseBadParametersAtStartUp) {
  struct Case {
    std::string binary, args, message;
  };
  const Case cases[] = {
      {SIM_ROBOT, "__name:=robot_bad_seed _scenario:=liu_b110 _seed:=-1",
       "parameter /robot_bad_seed/seed: value -1 is outside the allowed range [0, 2147483647]"},
      {SIM_ROBOT, "__name:=robot_bad_flag _scenario:=liu_b110 _use_cmd_vel:=maybe",
       "parameter /robot_bad_flag/use_cmd_vel: must be true or false"},
      {SIM_ROBOT, "__name:=robot_no_scenario", "parameter /robot_no_scenario/scenario: must not be empty"},
      {SIM_UHF_READER, "__name:=uhf_bad_scenario _scenario:=no_such_scenario",
       "parameter /uhf_bad_scenario/scenario: 'no_such_scenario' is neither a file nor a shipped scenario"},
      {SIM_UHF_READER, "__name:=uhf_hf_scenario _scenario:=navifloor_square_cw5",
       "parameter /uhf_hf_scenario/scenario: scenario 'navifloor_square_cw5' has no uhf_reader"},
      {SIM_HF_READER, "__name:=hf_bad_world _scenario:=navifloor_square_cw5 _world:=no_such_world",
       "parameter /hf_bad_world/world: 'no_such_world' is neither a file nor a shipped world"},
      {SIM_HF_READER, "__name:=hf_seed_text _scenario:=navifloor_square_cw5 _seed:=abc",
       "parameter /hf_seed_text/seed: must be a number, got 'abc'"},
  };
  for (const Case& c : cases) {
    const NodeRun r = runNode(c.binary, c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sim_node_params");
  return RUN_ALL_TESTS();
}
