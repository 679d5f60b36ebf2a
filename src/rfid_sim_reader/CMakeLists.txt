cmake_minimum_required(VERSION 3.10)
project(rfid_sim_reader)

find_package(catkin REQUIRED COMPONENTS rfid_msgs roscpp rosbag tf2 tf2_ros tf2_msgs geometry_msgs nav_msgs std_msgs  )
find_package(Eigen3 REQUIRED)

catkin_package()
