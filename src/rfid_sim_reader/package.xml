<?xml version="1.0"?>
<package format="2">
  <name>rfid_sim_reader</name>
  <version>0.1.0</version>
  <description>Simulated UHF (Impinj Speedway R1000, Alien ALR-8780) and HF (KTS SRR1356) RFID readers, a differential-drive and Mecanum robot with noisy odometry and an AMCL stand-in, shipped worlds and scenarios, and a deterministic dataset generator.</description>
  <maintainer email="rfid@example.org">RFID package set maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>rfid_core</depend>
  <depend>rfid_msgs</depend>
  <depend>rfid_llrp</depend>
  <depend>roscpp</depend>
  <depend>rosbag</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>std_msgs</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
</package>
