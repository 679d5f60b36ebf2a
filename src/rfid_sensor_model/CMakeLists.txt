cmake_minimum_required(VERSION 3.10)
project(rfid_sensor_model)

find_package(catkin REQUIRED COMPONENTS rfid_core rfid_msgs roscpp rosbag tf2 tf2_ros tf2_msgs geometry_msgs
  nav_msgs sensor_msgs visualization_msgs std_msgs diagnostic_updater)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)

# rfid_sensor_model_ros (ROS glue) exists only when nodes are built; the sanitizer build has only the core.
set(RFID_SENSOR_MODEL_LIBRARIES rfid_sensor_model)
if(RFID_BUILD_NODES)
  list(APPEND RFID_SENSOR_MODEL_LIBRARIES rfid_sensor_model_ros)
endif()

catkin_package(
  INCLUDE_DIRS include ${EIGEN3_INCLUDE_DIR}
  LIBRARIES ${RFID_SENSOR_MODEL_LIBRARIES}
  CATKIN_DEPENDS rfid_core rfid_msgs roscpp rosbag tf2 tf2_ros tf2_msgs geometry_msgs nav_msgs sensor_msgs
    visualization_msgs std_msgs diagnostic_updater
  DEPENDS YAML_CPP)

# ROS-free core: observation models, their learning and their files. No ROS header may appear here.
add_library(rfid_sensor_model
  src/AntennaModel.cpp
  src/AntennaModelFile.cpp
  src/AntennaModelLearner.cpp
  src/AntennaModelScore.cpp
  src/CsvReadLog.cpp
  src/DetectionArea.cpp
  src/ErrorStatistics.cpp
  src/Fingerprint.cpp
  src/FingerprintModel.cpp
  src/FingerprintModelFile.cpp
  src/FingerprintModelLearner.cpp
  src/OdometryNoiseLearner.cpp
  src/HistogramKde.cpp
  src/InventoryAdapterConfig.cpp
  src/InventoryGrouper.cpp
  src/MercuryReadParser.cpp
  src/ReaderClockCheck.cpp
  src/TagWorld.cpp
)
target_include_directories(rfid_sensor_model PUBLIC include)
target_include_directories(rfid_sensor_model SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIR})
target_link_libraries(rfid_sensor_model PUBLIC rfid_core yaml-cpp)

if(RFID_BUILD_NODES)
  # ROS glue shared by the nodes and offline twins of several packages (message conversion, bag tf, params).
  add_library(rfid_sensor_model_ros
    src/ros/BagLearning.cpp
    src/ros/BagTfBuffer.cpp
    src/ros/CsvBagImport.cpp
    src/ros/InventoryBagWriter.cpp
    src/ros/InventoryConversion.cpp
    src/ros/MercuryBagConversion.cpp
  )
  target_include_directories(rfid_sensor_model_ros PUBLIC include)
  target_include_directories(rfid_sensor_model_ros SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
  target_link_libraries(rfid_sensor_model_ros PUBLIC rfid_sensor_model rfid_core_ros ${catkin_LIBRARIES})
  add_dependencies(rfid_sensor_model_ros ${catkin_EXPORTED_TARGETS})

  # Offline CLIs.
  foreach(cli convert_mercury_bag evaluate_antenna_model evaluate_fingerprint_model import_csv learn_antenna_model
      learn_fingerprint_model)
    add_executable(${cli} src/nodes/${cli}.cpp)
    target_link_libraries(${cli} rfid_sensor_model_ros)
  endforeach()

  # Nodes: a <Name>Node class in its own files and a one-line main in src/nodes/<executable>.cpp.
  add_executable(antenna_model_view src/nodes/antenna_model_view.cpp src/nodes/AntennaModelViewNode.cpp)
  add_executable(inventory_adapter src/nodes/inventory_adapter.cpp src/nodes/InventoryAdapterNode.cpp)
  foreach(node antenna_model_view inventory_adapter)
    target_link_libraries(${node} rfid_sensor_model_ros)
  endforeach()

  if(RFID_BUILD_BENCHMARKS)
    find_package(benchmark REQUIRED)
    add_executable(bench_rfid_sensor_model bench/bench_rfid_sensor_model.cpp)
    target_link_libraries(bench_rfid_sensor_model rfid_sensor_model benchmark::benchmark)
  endif()

  catkin_install_python(PROGRAMS scripts/plot_antenna_model.py scripts/plot_fingerprint_model.py
    DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_rfid_sensor_model_core
    test/test_antenna_model.cpp
    test/test_csv_logs.cpp
    test/test_detection_area.cpp
    test/test_error_statistics.cpp
    test/test_fingerprint.cpp
    test/test_inventory_adapter_core.cpp
    test/test_learning.cpp
    test/test_model_files.cpp
    test/test_tag_world.cpp
  )
  target_link_libraries(test_rfid_sensor_model_core rfid_sensor_model gtest_main)
  # The shipped model files must stay loadable by this build.
  target_compile_definitions(test_rfid_sensor_model_core PRIVATE
    RFID_SENSOR_MODEL_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()

if(CATKIN_ENABLE_TESTING AND RFID_BUILD_NODES)
  find_package(rostest REQUIRED)
  catkin_add_gtest(test_rfid_sensor_model_ros test/test_bag_learning.cpp test/test_csv_bag_import.cpp test/test_ros_glue.cpp)
  target_link_libraries(test_rfid_sensor_model_ros rfid_sensor_model_ros gtest_main)
  add_rostest_gtest(test_antenna_model_view test/antenna_model_view.test test/test_antenna_model_view.cpp)
  target_link_libraries(test_antenna_model_view ${catkin_LIBRARIES})
  target_include_directories(test_antenna_model_view SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  add_dependencies(test_antenna_model_view antenna_model_view)
  add_rostest_gtest(test_inventory_adapter test/inventory_adapter_real_bag.test test/test_inventory_adapter.cpp)
  target_link_libraries(test_inventory_adapter ${catkin_LIBRARIES})
  target_include_directories(test_inventory_adapter SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  add_dependencies(test_inventory_adapter inventory_adapter ${catkin_EXPORTED_TARGETS})
  add_rostest_gtest(test_inventory_adapter_drops test/inventory_adapter_drops.test test/test_inventory_adapter_drops.cpp)
  target_link_libraries(test_inventory_adapter_drops ${catkin_LIBRARIES})
  target_include_directories(test_inventory_adapter_drops SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  add_dependencies(test_inventory_adapter_drops inventory_adapter ${catkin_EXPORTED_TARGETS})
  add_rostest_gtest(test_inventory_adapter_sim_time test/inventory_adapter_sim_time.test
                    test/test_inventory_adapter_sim_time.cpp)
  target_link_libraries(test_inventory_adapter_sim_time ${catkin_LIBRARIES})
  target_include_directories(test_inventory_adapter_sim_time SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  add_dependencies(test_inventory_adapter_sim_time inventory_adapter ${catkin_EXPORTED_TARGETS})
endif()

# libFuzzer targets, one per file loader (scripts/build.sh fuzz; scripts/fuzz.sh runs them).
rfid_add_fuzzer(fuzz_antenna_model_file fuzz/fuzz_antenna_model_file.cpp LIBS rfid_sensor_model)
rfid_add_fuzzer(fuzz_fingerprint_model_file fuzz/fuzz_fingerprint_model_file.cpp LIBS rfid_sensor_model)
rfid_add_fuzzer(fuzz_tag_world fuzz/fuzz_tag_world.cpp LIBS rfid_sensor_model)
rfid_add_fuzzer(fuzz_mercury_read fuzz/fuzz_mercury_read.cpp LIBS rfid_sensor_model)
rfid_add_fuzzer(fuzz_csv_reads fuzz/fuzz_csv_reads.cpp LIBS rfid_sensor_model)
rfid_add_fuzzer(fuzz_csv_poses fuzz/fuzz_csv_poses.cpp LIBS rfid_sensor_model)
