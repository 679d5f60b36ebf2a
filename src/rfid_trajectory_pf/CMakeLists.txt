cmake_minimum_required(VERSION 3.10)
project(rfid_trajectory_pf)

find_package(catkin REQUIRED COMPONENTS rfid_msgs rfid_sensor_model roscpp rosbag tf2 tf2_ros tf2_msgs
  tf2_geometry_msgs geometry_msgs nav_msgs std_msgs)
find_package(Eigen3 REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES rfid_trajectory_pf
  CATKIN_DEPENDS rfid_msgs rfid_sensor_model roscpp rosbag tf2 tf2_ros tf2_msgs tf2_geometry_msgs
    geometry_msgs nav_msgs std_msgs)

# ROS-free core: the trajectory particle filter and its evaluation. No ROS header may appear here.
add_library(rfid_trajectory_pf
  src/AncestryTree.cpp
  src/FingerprintBuilder.cpp
  src/FingerprintIndex.cpp
  src/OdometryMotionModel.cpp
  src/OdometryTracker.cpp
  src/SystematicResampler.cpp
  src/TrajectoryAlignment.cpp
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
    test/test_systematic_resampler.cpp
  )
  target_link_libraries(test_rfid_trajectory_pf_core rfid_trajectory_pf gtest_main)
endif()

if(RFID_BUILD_NODES)
  add_executable(estimate_trajectory src/cli/estimate_trajectory.cpp)
  target_include_directories(estimate_trajectory SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(estimate_trajectory rfid_trajectory_pf rfid_sensor_model_ros ${catkin_LIBRARIES})
  add_dependencies(estimate_trajectory ${catkin_EXPORTED_TARGETS})

  add_executable(evaluate_trajectory src/cli/evaluate_trajectory.cpp)
  target_link_libraries(evaluate_trajectory rfid_trajectory_pf)
endif()
