cmake_minimum_required(VERSION 3.10)
project(rfid_floor_localizer)

find_package(catkin REQUIRED COMPONENTS rfid_core rfid_msgs rfid_sensor_model roscpp rosbag tf2 tf2_ros tf2_msgs
  tf2_geometry_msgs geometry_msgs nav_msgs visualization_msgs std_msgs diagnostic_updater)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES rfid_floor_localizer
  CATKIN_DEPENDS rfid_core rfid_msgs rfid_sensor_model roscpp rosbag tf2 tf2_ros geometry_msgs nav_msgs
    visualization_msgs std_msgs)

# ROS-free core: floor map, Mecanum motion model, measurement model, MCPF / QEKF / QEFIR, global
# localization and the driver that runs them side by side. No ROS header may appear here.
add_library(rfid_floor_localizer
  src/FloorMap.cpp
  src/MecanumMotionModel.cpp
  src/FloorMeasurementModel.cpp
  src/Qekf.cpp
  src/Qefir.cpp
  src/Mcpf.cpp
  src/GlobalLocalization.cpp
  src/FloorLocalizer.cpp
  src/FloorPipeline.cpp
  src/FloorLocalizerConfig.cpp
  src/PoseEvaluation.cpp
  src/FloorCalibration.cpp
)
target_include_directories(rfid_floor_localizer PUBLIC include)
target_include_directories(rfid_floor_localizer SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIR})
target_link_libraries(rfid_floor_localizer PUBLIC rfid_sensor_model yaml-cpp)

if(RFID_BUILD_NODES)
  # Offline twin (bag in, TUM out) and the evaluator.
  add_executable(localize_floor src/cli/localize_floor.cpp)
  target_include_directories(localize_floor SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(localize_floor rfid_floor_localizer rfid_sensor_model_ros ${catkin_LIBRARIES})
  add_dependencies(localize_floor ${catkin_EXPORTED_TARGETS})

  add_executable(calibrate_floor src/cli/calibrate_floor.cpp)
  target_include_directories(calibrate_floor SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(calibrate_floor rfid_floor_localizer rfid_sensor_model_ros ${catkin_LIBRARIES})
  add_dependencies(calibrate_floor ${catkin_EXPORTED_TARGETS})

  add_executable(evaluate_poses src/cli/evaluate_poses.cpp)
  target_link_libraries(evaluate_poses rfid_floor_localizer)

  add_executable(rfid_floor_localizer_node src/nodes/floor_localizer_node.cpp src/nodes/FloorLocalizerNode.cpp)
  set_target_properties(rfid_floor_localizer_node PROPERTIES OUTPUT_NAME rfid_floor_localizer)
  target_include_directories(rfid_floor_localizer_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(rfid_floor_localizer_node rfid_floor_localizer rfid_sensor_model_ros ${catkin_LIBRARIES})
  add_dependencies(rfid_floor_localizer_node ${catkin_EXPORTED_TARGETS})

  if(RFID_BUILD_BENCHMARKS)
    find_package(benchmark REQUIRED)
    add_executable(bench_rfid_floor_localizer bench/bench_rfid_floor_localizer.cpp)
    target_link_libraries(bench_rfid_floor_localizer rfid_floor_localizer benchmark::benchmark)
  endif()
endif()

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_rfid_floor_localizer_core
    test/test_floor_map.cpp
    test/test_mecanum_motion_model.cpp
    test/test_floor_measurement_model.cpp
    test/test_estimators.cpp
    test/test_global_localization.cpp
    test/test_floor_localizer.cpp
    test/test_floor_pipeline.cpp
    test/test_config_and_evaluation.cpp
    test/test_floor_map_file.cpp
    test/test_floor_localizer_config_file.cpp
    test/test_floor_calibration.cpp
  )
  target_link_libraries(test_rfid_floor_localizer_core rfid_floor_localizer gtest_main)
  target_compile_definitions(test_rfid_floor_localizer_core PRIVATE
    TEST_CONFIG_FILE="${CMAKE_CURRENT_SOURCE_DIR}/config/floor_localizer.yaml"
    NAVIFLOOR_GRID_FILE="${CMAKE_CURRENT_SOURCE_DIR}/config/navifloor_floor.yaml"
    NAVIFLOOR_WORLD_FILE="${CMAKE_CURRENT_SOURCE_DIR}/../rfid_sim_reader/worlds/navifloor.yaml")
endif()

if(CATKIN_ENABLE_TESTING AND RFID_BUILD_NODES)
  find_package(rostest REQUIRED)
  add_rostest_gtest(test_floor_localizer_node test/floor_localizer_node.test test/test_floor_localizer_node.cpp)
  target_include_directories(test_floor_localizer_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_floor_localizer_node ${catkin_LIBRARIES})
  add_dependencies(test_floor_localizer_node ${catkin_EXPORTED_TARGETS} rfid_floor_localizer_node)
  add_rostest_gtest(test_floor_localizer_time_jump test/floor_localizer_time_jump.test test/test_floor_localizer_time_jump.cpp)
  target_include_directories(test_floor_localizer_time_jump SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_floor_localizer_time_jump rfid_floor_localizer ${catkin_LIBRARIES})
  add_dependencies(test_floor_localizer_time_jump ${catkin_EXPORTED_TARGETS} rfid_floor_localizer_node)
  target_compile_definitions(test_floor_localizer_time_jump PRIVATE
    NAVIFLOOR_GRID_FILE="${CMAKE_CURRENT_SOURCE_DIR}/config/navifloor_floor.yaml")
endif()

# libFuzzer targets, one per file loader (scripts/build.sh fuzz; scripts/fuzz.sh runs them).
rfid_add_fuzzer(fuzz_floor_map fuzz/fuzz_floor_map.cpp LIBS rfid_floor_localizer)
rfid_add_fuzzer(fuzz_floor_localizer_config fuzz/fuzz_floor_localizer_config.cpp LIBS rfid_floor_localizer)
