#include <ros/ros.h>

#include <rfid_core/ros/ParameterReading.h>

#include "TagMapMergerNode.h"
#include "rfid_tag_mapper/TagMapMergerConfig.h"

int main(int argc, char** argv) {
  rfid_tag_mapper::TagMapMergerConfig defaults;
  if (rfid_core::printParametersIfAsked(argc, argv, defaults.table())) return 0;
  return rfid_core::runNode(argc, argv, "tag_map_merger", [](ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    rfid_tag_mapper::TagMapMergerNode node(nh, pnh);
    ros::AsyncSpinner spinner(2);  // the query service answers while a map is merged
    spinner.start();
    ros::waitForShutdown();
    return 0;
  });
}
