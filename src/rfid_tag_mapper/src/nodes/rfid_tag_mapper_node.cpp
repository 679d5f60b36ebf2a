#include <rfid_core/ros/NodeMain.h>

#include "TagMapperNode.h"

int main(int argc, char** argv) {
  return rfid_core::spinNode<rfid_tag_mapper::TagMapperNode, rfid_tag_mapper::TagMapperParameters>(argc, argv, "rfid_tag_mapper");
}
