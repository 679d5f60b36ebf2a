#include "InventoryAdapterNode.h"
#include "rfid_core/ros/NodeMain.h"
#include "rfid_sensor_model/InventoryAdapterConfig.h"

int main(int argc, char** argv) {
  using namespace rfid_sensor_model;
  return rfid_core::spinNode<InventoryAdapterNode, InventoryAdapterConfig>(argc, argv, "inventory_adapter");
}
