#include <ros/ros.h>

#include <rfid_core/ros/ParameterReading.h>

#include "TagMapperNode.h"

int main(int argc, char** argv) {
  rfid_tag_mapper::TagMapperParameters defaults;
  if (rfid_core::printParametersIfAsked(argc, argv, defaults.table())) return 0;
  return rfid_core::runNode(argc, argv, "rfid_tag_mapper", [](ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    rfid_tag_mapper::TagMapperNode node{nh, pnh};
    ros::spin();
    return 0;
  });
}
