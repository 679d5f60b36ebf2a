cmake_minimum_required(VERSION 3.10)
project(rfid_sim_reader)

# The simulator depends on rfid_msgs, rfid_core (shared infrastructure, no models) and rfid_llrp's protocol
# library only: its physics never uses the estimators' models (DESIGN.md).
find_package(catkin REQUIRED COMPONENTS rfid_core rfid_msgs roscpp rosbag tf2 tf2_ros tf2_msgs geometry_msgs nav_msgs std_msgs)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES rfid_sim_reader
  CATKIN_DEPENDS rfid_core rfid_msgs roscpp rosbag tf2 tf2_ros tf2_msgs geometry_msgs nav_msgs std_msgs
  DEPENDS YAML_CPP)

# The simulated LLRP reader (SimLlrpReader, sim_llrp_reader) needs rfid_llrp's protocol library, which
# catkin builds first (package.xml); a build without rfid_llrp (RFID_PACKAGES without it) leaves it out.
if(TARGET rfid_llrp)
  set(RFID_SIM_LLRP ON)
  set(RFID_SIM_LLRP_SOURCES src/SimLlrpReader.cpp)
else()
  set(RFID_SIM_LLRP OFF)
  set(RFID_SIM_LLRP_SOURCES)
  message(STATUS "rfid_sim_reader: rfid_llrp is not in this build: no simulated LLRP reader")
endif()

configure_file(src/rfid_sim_reader_paths.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/rfid_sim_reader_paths.h @ONLY)

# ROS-free core: physics, robot, worlds, scenarios, the simulation loop. No ROS header may appear here.
add_library(rfid_sim_reader
  src/AmclStandIn.cpp
  src/ChannelHopper.cpp
  src/DataPaths.cpp
  src/DiffDriveOdometry.cpp
  src/HfReader.cpp
  src/MecanumOdometry.cpp
  src/PatchAntennaPattern.cpp
  src/PathFollower.cpp
  src/PoseHistory.cpp
  src/PoseLog.cpp
  src/ReadStatistics.cpp
  src/Scenario.cpp
  src/SimRunConfig.cpp
  src/ShadowingField.cpp
  ${RFID_SIM_LLRP_SOURCES}
  src/SimulatedRobot.cpp
  src/Simulation.cpp
  src/TagGrid.cpp
  src/UhfReader.cpp
  src/UhfReaderParams.cpp
  src/World.cpp
)
target_include_directories(rfid_sim_reader PUBLIC include PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_include_directories(rfid_sim_reader SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIR})
target_link_libraries(rfid_sim_reader PUBLIC rfid_core yaml-cpp)
if(RFID_SIM_LLRP)
  target_link_libraries(rfid_sim_reader PUBLIC rfid_llrp)
endif()

if(RFID_BUILD_NODES)
  # ROS glue shared by the CLI and the nodes: core samples -> messages.
  add_library(rfid_sim_reader_ros src/nodes/MessageConversion.cpp src/nodes/NodeSetup.cpp)
  target_include_directories(rfid_sim_reader_ros PUBLIC include src/nodes ${catkin_INCLUDE_DIRS})
  target_link_libraries(rfid_sim_reader_ros PUBLIC rfid_sim_reader rfid_core_ros ${catkin_LIBRARIES})
  add_dependencies(rfid_sim_reader_ros ${catkin_EXPORTED_TARGETS})

  add_executable(generate_dataset src/cli/generate_dataset.cpp)
  target_link_libraries(generate_dataset rfid_sim_reader_ros)

  # Raw read statistics of a real or simulated bag (README "Calibration").
  add_executable(read_statistics src/cli/read_statistics.cpp)
  target_link_libraries(read_statistics rfid_sim_reader_ros)

  # Nodes: a <Name>Node class in its own files and a one-line main in src/nodes/<executable>.cpp.
  add_executable(sim_robot src/nodes/sim_robot.cpp src/nodes/SimRobotNode.cpp)
  add_executable(sim_uhf_reader src/nodes/sim_uhf_reader.cpp src/nodes/SimUhfReaderNode.cpp)
  add_executable(sim_hf_reader src/nodes/sim_hf_reader.cpp src/nodes/SimHfReaderNode.cpp)
  foreach(node sim_robot sim_uhf_reader sim_hf_reader)
    target_link_libraries(${node} rfid_sim_reader_ros)
  endforeach()
  if(RFID_SIM_LLRP)
    add_executable(sim_llrp_reader src/nodes/sim_llrp_reader.cpp src/nodes/SimLlrpReaderNode.cpp)
    target_link_libraries(sim_llrp_reader rfid_sim_reader_ros)
  endif()

  if(RFID_BUILD_BENCHMARKS)
    find_package(benchmark REQUIRED)
    add_executable(bench_rfid_sim_reader bench/bench_rfid_sim_reader.cpp)
    target_link_libraries(bench_rfid_sim_reader rfid_sim_reader benchmark::benchmark)
  endif()
endif()

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_rfid_sim_reader_core
    test/test_hf_reader.cpp
    test/test_loaders.cpp
    test/test_odometry.cpp
    test/test_pose_log.cpp
    test/test_read_statistics.cpp
    test/test_simulation.cpp
    test/test_uhf_phase.cpp
    test/test_uhf_reader.cpp
    test/test_sim_run_config.cpp
  )
  target_link_libraries(test_rfid_sim_reader_core rfid_sim_reader gtest_main)
  if(RFID_SIM_LLRP)
    catkin_add_gtest(test_sim_llrp_reader test/test_sim_llrp_reader.cpp)
    target_link_libraries(test_sim_llrp_reader rfid_sim_reader gtest_main)
  endif()
  if(RFID_BUILD_NODES)
    find_package(rostest REQUIRED)
    add_rostest_gtest(test_sim_nodes test/sim_uhf_nodes.test test/test_sim_nodes.cpp)
    target_link_libraries(test_sim_nodes rfid_sim_reader_ros gtest)
    add_rostest(test/sim_hf_nodes.test DEPENDENCIES test_sim_nodes)
    add_rostest_gtest(test_sim_node_params test/sim_node_params.test test/test_sim_node_params.cpp)
    target_link_libraries(test_sim_node_params rfid_sim_reader_ros)
    target_compile_definitions(test_sim_node_params PRIVATE SIM_ROBOT="$<TARGET_FILE:sim_robot>"
                               SIM_UHF_READER="$<TARGET_FILE:sim_uhf_reader>" SIM_HF_READER="$<TARGET_FILE:sim_hf_reader>")
    add_dependencies(test_sim_node_params sim_robot sim_uhf_reader sim_hf_reader)
    catkin_add_gtest(test_generate_dataset test/test_generate_dataset.cpp)
    target_link_libraries(test_generate_dataset rfid_sim_reader_ros gtest_main)
    target_compile_definitions(test_generate_dataset PRIVATE GENERATE_DATASET="$<TARGET_FILE:generate_dataset>"
                               SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
    add_dependencies(test_generate_dataset generate_dataset)
  endif()
endif()

# libFuzzer targets, one per file loader (scripts/build.sh fuzz; scripts/fuzz.sh runs them; rfid_core/FuzzInputFile.h).
rfid_add_fuzzer(fuzz_sim_world fuzz/fuzz_sim_world.cpp LIBS rfid_sim_reader)
rfid_add_fuzzer(fuzz_sim_scenario fuzz/fuzz_sim_scenario.cpp LIBS rfid_sim_reader)
