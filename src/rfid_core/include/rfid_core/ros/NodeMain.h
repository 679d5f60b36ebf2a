// The main() of every node (library rfid_core_ros): a node is a <Name>Node class in its own files and its
// executable's main is one line, e.g.
//   int main(int argc, char** argv) { return rfid_core::spinNode<FloorLocalizerNode, FloorLocalizerConfig>(argc, argv, "rfid_floor_localizer"); }
// so that every node starts, prints its parameters and exits (0, 1, 2 as runNode) the same way.
#pragma once

#include <ros/ros.h>

#include <cstdint>

#include "rfid_core/ros/ParamCheck.h"
#include "rfid_core/ros/ParameterReading.h"

namespace rfid_core {

// A node that works in ROS callbacks, its parameters in Config's table: `<node> --print-parameters` prints
// the table (without starting ROS); otherwise Node(nh, pnh) is built and its callbacks run until shutdown,
// on `spinner_threads` threads (more than one: a service answers while another callback works).
template <class Node, class Config>
int spinNode(int argc, char** argv, const char* name, int spinner_threads = 1) {
  Config defaults;
  if (printParametersIfAsked(argc, argv, defaults.table())) return 0;
  return runNode(argc, argv, name, [spinner_threads](ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    Node node(nh, pnh);
    if (spinner_threads <= 1) {
      ros::spin();
    } else {
      ros::AsyncSpinner spinner(static_cast<std::uint32_t>(spinner_threads));
      spinner.start();
      ros::waitForShutdown();
    }
    return 0;
  });
}

// A node that runs its own loop (the simulator's, which steps in ROS time): Node(nh, pnh) is built and its
// run() returns the exit code.
template <class Node>
int runNodeLoop(int argc, char** argv, const char* name) {
  return runNode(argc, argv, name, [](ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    Node node(nh, pnh);
    return node.run();
  });
}

}  // namespace rfid_core
