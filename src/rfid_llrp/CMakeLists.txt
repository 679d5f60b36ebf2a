cmake_minimum_required(VERSION 3.10)
project(rfid_llrp)

# The protocol library (rfid_llrp) needs rfid_core (parameter tables) and rfid_msgs' CMake settings: rfid_sim_reader links
# it, and the simulator never depends on rfid_sensor_model. The node llrp_reader uses rfid_sensor_model's
# ReaderClockCheck and rfid_core's NodeDiagnostics and ParamCheck; those dependencies are not exported.
find_package(catkin REQUIRED COMPONENTS rfid_core rfid_msgs)
if(RFID_BUILD_NODES)
  find_package(catkin REQUIRED COMPONENTS rfid_msgs roscpp diagnostic_updater rfid_core rfid_sensor_model)
endif()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES rfid_llrp
  CATKIN_DEPENDS rfid_core rfid_msgs)

# ROS-free core: codec, round assembly, TCP client. No ROS header may appear here.
add_library(rfid_llrp
  src/ClientMessages.cpp
  src/LlrpClient.cpp
  src/LlrpReaderConfig.cpp
  src/Message.cpp
  src/ReaderMessages.cpp
  src/RoundAssembler.cpp
  src/TcpConnection.cpp
)
target_include_directories(rfid_llrp PUBLIC include)
find_package(Threads REQUIRED)
target_link_libraries(rfid_llrp PUBLIC rfid_core Threads::Threads)

if(RFID_BUILD_NODES)
  # ROS glue: rounds -> rfid_msgs/Inventory (shared by the node and the benchmark).
  add_library(rfid_llrp_ros src/nodes/InventoryFromRound.cpp)
  target_include_directories(rfid_llrp_ros PUBLIC include src/nodes)
  target_include_directories(rfid_llrp_ros SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
  target_link_libraries(rfid_llrp_ros PUBLIC rfid_llrp ${catkin_LIBRARIES})
  add_dependencies(rfid_llrp_ros ${catkin_EXPORTED_TARGETS})

  add_executable(llrp_reader src/nodes/llrp_reader.cpp src/nodes/LlrpReaderNode.cpp)
  target_link_libraries(llrp_reader rfid_llrp_ros)

  if(RFID_BUILD_BENCHMARKS)
    find_package(benchmark REQUIRED)
    add_executable(bench_rfid_llrp bench/bench_rfid_llrp.cpp)
    target_link_libraries(bench_rfid_llrp rfid_llrp_ros benchmark::benchmark)
  endif()
endif()

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_rfid_llrp_core test/test_codec.cpp test/test_round_assembler.cpp test/test_client.cpp)
  target_link_libraries(test_rfid_llrp_core rfid_llrp gtest_main)
  if(RFID_BUILD_NODES)
    find_package(rostest REQUIRED)
    add_rostest_gtest(test_llrp_reader_params test/llrp_reader_params.test test/test_llrp_reader_params.cpp)
    target_link_libraries(test_llrp_reader_params ${catkin_LIBRARIES})
    target_include_directories(test_llrp_reader_params SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
    target_compile_definitions(test_llrp_reader_params PRIVATE LLRP_READER="$<TARGET_FILE:llrp_reader>")
    add_dependencies(test_llrp_reader_params llrp_reader)
  endif()
endif()

# libFuzzer target on the decoders (scripts/build.sh fuzz; scripts/fuzz.sh runs it).
rfid_add_fuzzer(fuzz_llrp_decoder fuzz/fuzz_llrp_decoder.cpp LIBS rfid_llrp)
