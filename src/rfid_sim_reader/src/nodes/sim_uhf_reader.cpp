#include "SimUhfReaderNode.h"
#include "rfid_core/ros/NodeMain.h"

int main(int argc, char** argv) {
  return rfid_core::runNodeLoop<rfid_sim_reader::SimUhfReaderNode>(argc, argv, "sim_uhf_reader");
}
