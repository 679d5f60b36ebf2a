#include "AntennaModelViewNode.h"
#include "rfid_core/ros/NodeMain.h"
#include "rfid_sensor_model/AntennaModelViewConfig.h"

int main(int argc, char** argv) {
  using namespace rfid_sensor_model;
  return rfid_core::spinNode<AntennaModelViewNode, AntennaModelViewConfig>(argc, argv, "antenna_model_view");
}
