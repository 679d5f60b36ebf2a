#include "LlrpReaderNode.h"
#include "rfid_core/ros/NodeMain.h"
#include "rfid_llrp/LlrpReaderConfig.h"

int main(int argc, char** argv) {
  using namespace rfid_llrp;
  return rfid_core::spinNode<LlrpReaderNode, LlrpReaderConfig>(argc, argv, "llrp_reader");
}
