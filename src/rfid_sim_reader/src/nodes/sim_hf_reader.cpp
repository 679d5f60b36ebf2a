#include "SimHfReaderNode.h"
#include "rfid_core/ros/NodeMain.h"

int main(int argc, char** argv) {
  return rfid_core::runNodeLoop<rfid_sim_reader::SimHfReaderNode>(argc, argv, "sim_hf_reader");
}
