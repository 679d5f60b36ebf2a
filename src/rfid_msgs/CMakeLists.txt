cmake_minimum_required(VERSION 3.10)
project(rfid_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs)

add_message_files(FILES TagRead.msg Inventory.msg TagEstimate.msg TagMap.msg)
add_service_files(FILES SaveMap.srv LoadMap.srv ResetTag.srv QueryTags.srv)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs
  CFG_EXTRAS rfid_msgs-extras.cmake)
