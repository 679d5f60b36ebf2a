<?xml version="1.0"?>
<package format="2">
  <name>rfid_tag_mapper</name>
  <version>0.1.0</version>
  <description>Per-tag 3D particle filters that map UHF RFID tags from a localized robot with stereo antennas, negative information and KLD-sampling (Liu, Koch and Zell).</description>
  <maintainer email="rfid@example.org">RFID package set maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>rfid_core</depend>
  <depend>rfid_msgs</depend>
  <depend>rfid_sensor_model</depend>
  <depend>roscpp</depend>
  <depend>rosbag</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_msgs</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>diagnostic_updater</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <test_depend>rostest</test_depend>
  <test_depend>rfid_sim_reader</test_depend>
  <test_depend>gtest</test_depend>
</package>
