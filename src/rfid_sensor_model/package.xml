<?xml version="1.0"?>
<package format="2">
  <name>rfid_sensor_model</name>
  <version>0.1.0</version>
  <description>Observation models of the RFID package set: the learned 3D antenna model (detection rate
    and RSS), the fingerprint similarity model and the HF floor detection area. Learn, store, load, view.</description>
  <maintainer email="rfid@example.org">RFID package set maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>rfid_core</depend>
  <depend>rfid_msgs</depend>
  <depend>roscpp</depend>
  <depend>rosbag</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>std_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
</package>
