<?xml version="1.0"?>
<package format="2">
  <name>rfid_core</name>
  <version>0.1.0</version>
  <description>Shared infrastructure of the RFID package set, below every other package (the simulator's
    included): planar poses, strict YAML reading, parameter tables, atomic files, command lines, progress
    bars, time-jump detection, drop counters, TUM trajectories, systematic resampling; and in rfid_core_ros
    the ROS parameter reading and node diagnostics. It holds no observation or motion model.</description>
  <maintainer email="rfid@example.org">RFID package set maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>rfid_msgs</depend>
  <depend>roscpp</depend>
  <depend>diagnostic_updater</depend>
  <depend>geometry_msgs</depend>
  <depend>tf2</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
</package>
