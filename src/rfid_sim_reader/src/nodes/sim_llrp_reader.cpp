#include "SimLlrpReaderNode.h"
#include "rfid_core/ros/NodeMain.h"

int main(int argc, char** argv) {
  return rfid_core::runNodeLoop<rfid_sim_reader::SimLlrpReaderNode>(argc, argv, "sim_llrp_reader");
}
