<?xml version="1.0"?>
<package format="2">
  <name>rfid_llrp</name>
  <version>0.1.0</version>
  <description>Native LLRP (EPCglobal Low Level Reader Protocol 1.0.1 / 1.1) reader driver: a ROS-free protocol
    library (codec, round assembly, TCP client with reconnection) and the node llrp_reader, which publishes
    rfid_msgs/Inventory rounds from Impinj and other LLRP readers.</description>
  <maintainer email="rfid@example.org">RFID package set maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>rfid_core</depend>
  <depend>rfid_msgs</depend>
  <!-- the node only (clock check, diagnostics, parameter checks); the protocol library does not use it and
       it is not exported, so rfid_sim_reader (which links the library) does not get it -->
  <build_depend>rfid_sensor_model</build_depend>
  <exec_depend>rfid_sensor_model</exec_depend>
  <build_depend>roscpp</build_depend>
  <exec_depend>roscpp</exec_depend>
  <build_depend>diagnostic_updater</build_depend>
  <exec_depend>diagnostic_updater</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
</package>
