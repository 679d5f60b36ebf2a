#include "FloorLocalizerNode.h"
#include "rfid_core/ros/NodeMain.h"

int main(int argc, char** argv) {
  using namespace rfid_floor_localizer;
  return rfid_core::spinNode<FloorLocalizerNode, FloorLocalizerConfig>(argc, argv, "rfid_floor_localizer");
}
