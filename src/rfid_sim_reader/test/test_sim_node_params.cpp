// The sim nodes' parameter checks: nodeParam on the parameter server, and each node started with a bad
// parameter stops with exit code 2 and a message naming the parameter and the allowed range.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cstdio>
#include <string>
#include <sys/wait.h>

#include "NodeParams.h"

using namespace rfid_sim_reader;

namespace {

struct NodeRun {
  int exit_code = -1;
  std::string output;
};

// Runs a node binary against this test's master (ROS_MASTER_URI is inherited), stderr included.
NodeRun runNode(const std::string& binary, const std::string& args) {
  NodeRun r;
  const std::string command = binary + " " + args + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  char buffer[512];
  while (std::fgets(buffer, sizeof(buffer), pipe) != nullptr) r.output += buffer;
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace

TEST(NodeParams, TypesRangesAndRequiredNames) {
  ros::NodeHandle pnh("~");
  pnh.setParam("seed", 7);
  pnh.setParam("bad_seed", -1);
  pnh.setParam("seed_as_text", std::string("seven"));
  pnh.setParam("empty_world", std::string(""));
  EXPECT_EQ(nodeParam<int>(pnh, "seed", 0, 0, 100), 7);
  EXPECT_EQ(nodeParam<int>(pnh, "unset", 3, 0, 100), 3);
  try {
    nodeParam<int>(pnh, "bad_seed", 0, 0, 100);
    FAIL() << "no exception";
  } catch (const NodeParamError& e) {
    EXPECT_EQ(std::string(e.what()), "parameter " + pnh.resolveName("bad_seed") +
                                         ": value -1 is outside the allowed range [0, 100]");
  }
  EXPECT_THROW(nodeParam<int>(pnh, "seed_as_text", 0, 0, 100), NodeParamError);
  EXPECT_THROW(nodeParam<bool>(pnh, "seed_as_text", false), NodeParamError);
  EXPECT_THROW(nodeParamName(pnh, "missing", true, "", "a scenario"), NodeParamError);
  EXPECT_THROW(nodeParamName(pnh, "empty_world", false, "liu_lab", "a world"), NodeParamError);
  EXPECT_EQ(nodeParamName(pnh, "missing", false, "liu_lab", "a world"), "liu_lab");
}

TEST(SimNodes, RefuseBadParametersAtStartUp) {
  struct Case {
    std::string binary, args, message;
  };
  const Case cases[] = {
      {SIM_ROBOT, "__name:=robot_bad_seed _scenario:=liu_b110 _seed:=-1",
       "parameter /robot_bad_seed/seed: value -1 is outside the allowed range [0, 2147483647]"},
      {SIM_ROBOT, "__name:=robot_bad_flag _scenario:=liu_b110 _use_cmd_vel:=maybe",
       "parameter /robot_bad_flag/use_cmd_vel: has the wrong type"},
      {SIM_ROBOT, "__name:=robot_no_scenario", "parameter /robot_no_scenario/scenario: is required"},
      {SIM_UHF_READER, "__name:=uhf_bad_scenario _scenario:=no_such_scenario",
       "parameter /uhf_bad_scenario/scenario: 'no_such_scenario' is neither a file nor a shipped scenario"},
      {SIM_UHF_READER, "__name:=uhf_hf_scenario _scenario:=navifloor_square_cw5",
       "parameter /uhf_hf_scenario/scenario: scenario 'navifloor_square_cw5' has no uhf_reader"},
      {SIM_HF_READER, "__name:=hf_bad_world _scenario:=navifloor_square_cw5 _world:=no_such_world",
       "parameter /hf_bad_world/world: 'no_such_world' is neither a file nor a shipped world"},
      {SIM_HF_READER, "__name:=hf_seed_text _scenario:=navifloor_square_cw5 _seed:=abc",
       "parameter /hf_seed_text/seed: has the wrong type"},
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
