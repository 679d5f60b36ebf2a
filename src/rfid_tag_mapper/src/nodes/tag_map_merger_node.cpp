#include <rfid_core/ros/NodeMain.h>

#include "TagMapMergerNode.h"
#include "rfid_tag_mapper/TagMapMergerConfig.h"

// Two spinner threads: the query service answers while a map is merged.
int main(int argc, char** argv) {
  return rfid_core::spinNode<rfid_tag_mapper::TagMapMergerNode, rfid_tag_mapper::TagMapMergerConfig>(argc, argv, "tag_map_merger", 2);
}
