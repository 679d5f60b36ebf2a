cmake_minimum_required(VERSION 3.10)
project(rfid_core)

# rfid_msgs only for the shared CMake settings (warnings, sanitizers, rfid_add_fuzzer).
find_package(catkin REQUIRED COMPONENTS rfid_msgs)
if(RFID_BUILD_NODES)
  find_package(catkin REQUIRED COMPONENTS rfid_msgs roscpp diagnostic_updater geometry_msgs tf2)
endif()
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)

set(RFID_CORE_LIBRARIES rfid_core)
if(RFID_BUILD_NODES)
  list(APPEND RFID_CORE_LIBRARIES rfid_core_ros)
endif()

catkin_package(
  INCLUDE_DIRS include ${EIGEN3_INCLUDE_DIR}
  LIBRARIES ${RFID_CORE_LIBRARIES}
  CATKIN_DEPENDS rfid_msgs
  DEPENDS YAML_CPP)

# ROS-free: no ROS header may appear here.
add_library(rfid_core
  src/AtomicFile.cpp
  src/CommandLine.cpp
  src/CsvPoseLog.cpp
  src/CsvRows.cpp
  src/DropCounters.cpp
  src/ParameterTable.cpp
  src/ProgressBar.cpp
  src/SystematicResampler.cpp
  src/TimeJumpDetector.cpp
  src/TumTrajectory.cpp
  src/YamlMap.cpp
)
target_include_directories(rfid_core PUBLIC include)
target_include_directories(rfid_core SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIR})
target_link_libraries(rfid_core PUBLIC yaml-cpp)

if(RFID_BUILD_NODES)
  # ROS glue of every node: parameter reading (rfid_core/ros/ParamCheck.h), /diagnostics
  # (rfid_core/ros/NodeDiagnostics.h) and pose messages (rfid_core/ros/PoseConversion.h). Header-only today; an INTERFACE library carries the include paths.
  add_library(rfid_core_ros INTERFACE)
  target_include_directories(rfid_core_ros INTERFACE include)
  target_include_directories(rfid_core_ros SYSTEM INTERFACE ${catkin_INCLUDE_DIRS})
  target_link_libraries(rfid_core_ros INTERFACE rfid_core ${catkin_LIBRARIES})
endif()

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_rfid_core
    test/test_command_line.cpp
    test/test_parameter_table.cpp
    test/test_pose2.cpp
    test/test_systematic_resampler.cpp
    test/test_time_jump.cpp
    test/test_tum_trajectory.cpp
  )
  target_link_libraries(test_rfid_core rfid_core gtest_main)
endif()

if(CATKIN_ENABLE_TESTING AND RFID_BUILD_NODES)
  find_package(rostest REQUIRED)
  add_rostest_gtest(test_param_check test/param_check.test test/test_param_check.cpp)
  target_link_libraries(test_param_check rfid_core_ros)
endif()

# libFuzzer targets (scripts/build.sh fuzz; scripts/fuzz.sh runs them).
rfid_add_fuzzer(fuzz_tum_trajectory fuzz/fuzz_tum_trajectory.cpp LIBS rfid_core)
