cmake_minimum_required(VERSION 3.10)
project(rfid_floor_localizer)

find_package(catkin REQUIRED COMPONENTS rfid_msgs rfid_sensor_model roscpp rosbag tf2 tf2_ros tf2_msgs tf2_geometry_msgs geometry_msgs nav_msgs visualization_msgs std_msgs diagnostic_updater  )
find_package(Eigen3 REQUIRED)

catkin_package()
