#include <ros/ros.h>

#include "TagMapMergerNode.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "tag_map_merger");
  ros::NodeHandle nh, pnh("~");
  rfid_tag_mapper::TagMapMergerNode node(nh, pnh);
  ros::AsyncSpinner spinner(2);  // the query service answers while a map is merged
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
