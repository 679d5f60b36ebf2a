#include "SimRobotNode.h"
#include "rfid_core/ros/NodeMain.h"

int main(int argc, char** argv) {
  return rfid_core::runNodeLoop<rfid_sim_reader::SimRobotNode>(argc, argv, "sim_robot");
}
