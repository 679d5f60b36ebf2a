// llrp_reader started with a bad parameter stops at start-up with exit code 2 and a message naming the
// parameter and what is allowed (the test starts the node itself against rostest's master).
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cstdio>
#include <string>
#include <vector>

#include "rfid_core/TestNodeRun.h"

namespace {

rfid_core_test::NodeRun runNode(const std::string& args) { return rfid_core_test::runNode(LLRP_READER, args); }

}  // namespace

TEST(LlrpReaderParams, RefusedAtStartUp) {
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {"__name:=no_host", "parameter /no_host/host: is required"},
      {"__name:=bad_port _host:=127.0.0.1 _port:=0", "parameter /bad_port/port: value 0 is outside the allowed range [1, 65535]"},
      {"__name:=frames _host:=127.0.0.1", "parameter /frames/antenna_frames: has 1 entries, antenna_ports 2: one frame per port"},
      {"__name:=twice _host:=127.0.0.1", "parameter /twice/antenna_ports: names port 1 twice"},
      {"__name:=port_zero _host:=127.0.0.1", "parameter /port_zero/antenna_ports: has 0, outside the allowed range [1, 65535]"},
      {"__name:=frame_twice _host:=127.0.0.1", "parameter /frame_twice/antenna_frames: names 'a' twice"},
      {"__name:=ports_text _host:=127.0.0.1", "parameter /ports_text/antenna_ports: must be a list of integers"},
      {"__name:=power _host:=127.0.0.1 _tx_power:=50.0", "parameter /power/tx_power: value 50 is outside the allowed range [0, 40]"},
      {"__name:=clock _host:=127.0.0.1 _clock:=ntp", "parameter /clock/clock: value 'ntp' is not one of: offset, reader"},
      {"__name:=impinj _host:=127.0.0.1 _impinj_extensions:=yes",
       "parameter /impinj/impinj_extensions: value 'yes' is not one of: auto, on, off"},
      {"__name:=backoff _host:=127.0.0.1 _reconnect_min:=2.0 _reconnect_max:=1.0",
       "parameter /backoff/reconnect_max: must be >= reconnect_min"},
      {"__name:=session _host:=127.0.0.1 _session:=4", "parameter /session/session: value 4 is outside the allowed range [-1, 3]"},
      {"__name:=type _host:=127.0.0.1 _round_duration:=long", "parameter /type/round_duration: must be a number, got 'long'"},
  };
  // Lists cannot be given as _name:=[...] on the command line (roscpp reads them as strings).
  ros::param::set("/frames/antenna_ports", std::vector<int>{1, 2});
  ros::param::set("/frames/antenna_frames", std::vector<std::string>{"a"});
  ros::param::set("/twice/antenna_ports", std::vector<int>{1, 1});
  ros::param::set("/twice/antenna_frames", std::vector<std::string>{"a", "b"});
  ros::param::set("/port_zero/antenna_ports", std::vector<int>{0});
  ros::param::set("/port_zero/antenna_frames", std::vector<std::string>{"a"});
  ros::param::set("/frame_twice/antenna_ports", std::vector<int>{1, 2});
  ros::param::set("/frame_twice/antenna_frames", std::vector<std::string>{"a", "a"});
  ros::param::set("/ports_text/antenna_ports", std::string("[1, 2]"));
  for (const Case& c : cases) {
    const rfid_core_test::NodeRun r = runNode(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_llrp_reader_params");
  return RUN_ALL_TESTS();
}
