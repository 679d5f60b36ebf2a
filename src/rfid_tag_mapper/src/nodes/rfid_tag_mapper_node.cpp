#include <ros/ros.h>

#include "TagMapperNode.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "rfid_tag_mapper");
  try {
    rfid_tag_mapper::TagMapperNode node{ros::NodeHandle(), ros::NodeHandle("~")};
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("rfid_tag_mapper: " << e.what());
    return 1;
  }
  return 0;
}
