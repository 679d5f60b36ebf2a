#include "TrajectoryPfNode.h"
#include "rfid_core/ros/NodeMain.h"
#include "rfid_trajectory_pf/TrajectoryConfigFile.h"

int main(int argc, char** argv) {
  using namespace rfid_trajectory_pf;
  return rfid_core::spinNode<TrajectoryPfNode, TrajectoryConfig>(argc, argv, "rfid_trajectory_pf");
}
