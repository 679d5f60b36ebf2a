cmake_minimum_required(VERSION 3.10)
project(rfid_trajectory_pf)

find_package(catkin REQUIRED COMPONENTS rfid_core rfid_msgs rfid_sensor_model roscpp rosbag tf2 tf2_ros tf2_msgs
  tf2_geometry_msgs geometry_msgs nav_msgs std_msgs diagnostic_updater diagnostic_msgs)
find_package(Eigen3 REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES rfid_trajectory_pf
  CATKIN_DEPENDS rfid_core rfid_msgs rfid_sensor_model roscpp rosbag tf2 tf2_ros tf2_msgs tf2_geometry_msgs
    geometry_msgs nav_msgs std_msgs diagnostic_updater diagnostic_msgs)

# ROS-free core: the trajectory particle filter and its evaluation. No ROS header may appear here.
add_library(rfid_trajectory_pf
  src/AncestryTree.cpp
  src/FingerprintBuilder.cpp
  src/FingerprintIndex.cpp
  src/OdometryMotionModel.cpp
  src/OdometryTracker.cpp
  src/TrajectoryAlignment.cpp
  src/TrajectoryConfigFile.cpp
  src/TrajectoryEstimator.cpp
  src/TrajectoryFilter.cpp
)
target_include_directories(rfid_trajectory_pf PUBLIC include)
target_include_directories(rfid_trajectory_pf SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIR})
target_link_libraries(rfid_trajectory_pf PUBLIC rfid_sensor_model)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_rfid_trajectory_pf_core
    test/test_ancestry_tree.cpp
    test/test_fingerprint_index.cpp
    test/test_motion_model.cpp
    test/test_trajectory_alignment.cpp
    test/test_trajectory_filter.cpp
    test/test_trajectory_estimator.cpp
    test/test_trajectory_config_file.cpp
  )
  target_link_libraries(test_rfid_trajectory_pf_core rfid_trajectory_pf gtest_main)
  target_compile_definitions(test_rfid_trajectory_pf_core PRIVATE
    RFID_TRAJECTORY_PF_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config")
endif()

if(RFID_BUILD_NODES)
  # Inventories come in through rfid_sensor_model_ros's conversion (its intake policy), odometry as Pose2.
  add_executable(estimate_trajectory src/cli/estimate_trajectory.cpp)
  target_link_libraries(estimate_trajectory rfid_trajectory_pf rfid_sensor_model_ros)
  add_dependencies(estimate_trajectory ${catkin_EXPORTED_TARGETS})

  add_executable(rfid_trajectory_pf_node src/nodes/trajectory_pf_node.cpp src/nodes/TrajectoryPfNode.cpp)
  set_target_properties(rfid_trajectory_pf_node PROPERTIES OUTPUT_NAME rfid_trajectory_pf)
  target_link_libraries(rfid_trajectory_pf_node rfid_trajectory_pf rfid_sensor_model_ros)
  add_dependencies(rfid_trajectory_pf_node ${catkin_EXPORTED_TARGETS})

  add_executable(evaluate_trajectory src/cli/evaluate_trajectory.cpp)
  target_link_libraries(evaluate_trajectory rfid_trajectory_pf)
endif()

if(CATKIN_ENABLE_TESTING AND RFID_BUILD_NODES)
  find_package(rostest REQUIRED)
  add_rostest_gtest(test_trajectory_pf_node test/trajectory_pf_node.test test/test_trajectory_pf_node.cpp)
  target_link_libraries(test_trajectory_pf_node rfid_trajectory_pf rfid_sensor_model_ros)
  # The node under use_sim_time: clock 0 at start-up, a jump back (rosbag play --loop).
  find_package(rosgraph_msgs REQUIRED)
  add_rostest_gtest(test_trajectory_pf_sim_time test/trajectory_pf_sim_time.test test/test_trajectory_pf_sim_time.cpp)
  target_include_directories(test_trajectory_pf_sim_time SYSTEM PRIVATE ${rosgraph_msgs_INCLUDE_DIRS})
  target_link_libraries(test_trajectory_pf_sim_time rfid_trajectory_pf rfid_sensor_model_ros)
endif()

if(RFID_BUILD_NODES)
  if(RFID_BUILD_BENCHMARKS)
    find_package(benchmark REQUIRED)
    add_executable(bench_rfid_trajectory_pf bench/bench_rfid_trajectory_pf.cpp)
    target_link_libraries(bench_rfid_trajectory_pf rfid_trajectory_pf benchmark::benchmark)
  endif()
endif()

# libFuzzer target for the one file loader of this package (scripts/build.sh fuzz; scripts/fuzz.sh runs it).
rfid_add_fuzzer(fuzz_trajectory_config_file fuzz/fuzz_trajectory_config_file.cpp LIBS rfid_trajectory_pf)
