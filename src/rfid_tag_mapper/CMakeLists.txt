cmake_minimum_required(VERSION 3.10)
project(rfid_tag_mapper)

find_package(catkin REQUIRED COMPONENTS rfid_core rfid_msgs rfid_sensor_model roscpp rosbag tf2 tf2_ros tf2_msgs
  tf2_geometry_msgs geometry_msgs nav_msgs sensor_msgs visualization_msgs std_msgs std_srvs diagnostic_updater)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES rfid_tag_mapper
  CATKIN_DEPENDS rfid_core rfid_msgs rfid_sensor_model
)

# ROS-free core: per-tag particle filters, KLD-sampling, the multi-tag mapper and its map file; the
# pipeline shared by the node and map_tags, and the parameter table.
add_library(rfid_tag_mapper
  src/AmclOdometryPoses.cpp
  src/CellLikelihoodTable.cpp
  src/ChiSquareQuantile.cpp
  src/MapCalibration.cpp
  src/KldSampler.cpp
  src/MapFileKeeper.cpp
  src/RoundQueue.cpp
  src/SiteZones.cpp
  src/PhaseLikelihood.cpp
  src/PhaseResidualLearner.cpp
  src/PhaseResidualModel.cpp
  src/PhaseTrack.cpp
  src/TagFilter.cpp
  src/TagMapExport.cpp
  src/TagMapFile.cpp
  src/TagMapMerger.cpp
  src/TagMapMergerConfig.cpp
  src/TagMapper.cpp
  src/TagMapperParameters.cpp
  src/TagMapperPipeline.cpp
)
target_include_directories(rfid_tag_mapper PUBLIC include)
target_include_directories(rfid_tag_mapper SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(rfid_tag_mapper PUBLIC rfid_sensor_model yaml-cpp Threads::Threads)

if(RFID_BUILD_NODES)
  add_executable(map_tags src/cli/map_tags.cpp)
  target_link_libraries(map_tags rfid_tag_mapper rfid_sensor_model_ros ${catkin_LIBRARIES})
  target_include_directories(map_tags SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  add_dependencies(map_tags ${catkin_EXPORTED_TARGETS})

  add_executable(rfid_tag_mapper_node src/nodes/rfid_tag_mapper_node.cpp src/nodes/TagMapperNode.cpp
    src/nodes/TagMapMessages.cpp)
  set_target_properties(rfid_tag_mapper_node PROPERTIES OUTPUT_NAME rfid_tag_mapper)
  target_link_libraries(rfid_tag_mapper_node rfid_tag_mapper rfid_sensor_model_ros ${catkin_LIBRARIES})
  target_include_directories(rfid_tag_mapper_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  add_dependencies(rfid_tag_mapper_node ${catkin_EXPORTED_TARGETS})

  add_executable(evaluate_map src/cli/evaluate_map.cpp)
  target_link_libraries(evaluate_map rfid_tag_mapper)

  # The site map from N shard mappers (issue 20), and the map files' merge / CSV / query tool.
  add_executable(tag_map_merger src/nodes/tag_map_merger_node.cpp src/nodes/TagMapMergerNode.cpp
    src/nodes/TagMapMessages.cpp)
  target_link_libraries(tag_map_merger rfid_tag_mapper rfid_sensor_model_ros ${catkin_LIBRARIES})
  target_include_directories(tag_map_merger SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  add_dependencies(tag_map_merger ${catkin_EXPORTED_TARGETS})
  add_executable(tag_map_tool src/cli/tag_map_tool.cpp)
  target_link_libraries(tag_map_tool rfid_tag_mapper)

  if(RFID_BUILD_BENCHMARKS)
    find_package(benchmark REQUIRED)
    add_executable(bench_rfid_tag_mapper bench/bench_rfid_tag_mapper.cpp)
    target_link_libraries(bench_rfid_tag_mapper rfid_tag_mapper benchmark::benchmark)
  endif()

  install(TARGETS rfid_tag_mapper_node map_tags evaluate_map tag_map_merger tag_map_tool RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
endif()

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_rfid_tag_mapper_core
    test/test_chi_square.cpp
    test/test_kld_sampler.cpp
    test/test_map_calibration.cpp
    test/test_phase.cpp
    test/test_phase_residual_model.cpp
    test/test_read_rate.cpp
    test/test_tag_filter.cpp
    test/test_tag_map_file.cpp
    test/test_tag_map_merger.cpp
    test/test_tag_map_merger_config.cpp
    test/test_tag_mapper.cpp
    test/test_tag_mapper_parameters.cpp
    test/test_tag_mapper_pipeline.cpp
  )
  target_link_libraries(test_rfid_tag_mapper_core rfid_tag_mapper gtest_main)
  # The parameter tests read config/tag_mapper.yaml and config/tag_map_merger.yaml from the source tree.
  target_compile_definitions(test_rfid_tag_mapper_core PRIVATE RFID_TAG_MAPPER_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()

if(CATKIN_ENABLE_TESTING AND RFID_BUILD_NODES)
  find_package(rostest REQUIRED)
  add_rostest_gtest(test_tag_mapper_node test/tag_mapper_node.test test/test_tag_mapper_node.cpp)
  target_link_libraries(test_tag_mapper_node rfid_tag_mapper ${catkin_LIBRARIES})
  target_include_directories(test_tag_mapper_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  add_dependencies(test_tag_mapper_node rfid_tag_mapper_node ${catkin_EXPORTED_TARGETS})
  add_rostest(test/tag_mapper_node_amcl.test DEPENDENCIES test_tag_mapper_node)
  # The phase mode rss+phase with odometry baselines, live (the odometry pose lookup of the node). Not in the
  # sanitizer build: there the node, several times slower, falls behind the 10x replay (17 of 65 tags in a
  # clean-clone run); its code runs sanitized in tag_mapper_node.test and the phase gtests.
  if(NOT CMAKE_CXX_FLAGS MATCHES "sanitize=address")
    add_rostest(test/tag_mapper_node_phase.test DEPENDENCIES test_tag_mapper_node)
  endif()
  # A bad parameter stops rfid_tag_mapper and tag_map_merger with exit code 2 naming it.
  add_rostest_gtest(test_tag_mapper_params test/tag_mapper_params.test test/test_tag_mapper_params.cpp)
  target_link_libraries(test_tag_mapper_params ${catkin_LIBRARIES})
  target_include_directories(test_tag_mapper_params SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_compile_definitions(test_tag_mapper_params PRIVATE TAG_MAPPER="$<TARGET_FILE:rfid_tag_mapper_node>"
    TAG_MAP_MERGER="$<TARGET_FILE:tag_map_merger>")
  add_dependencies(test_tag_mapper_params rfid_tag_mapper_node tag_map_merger)
  # Reliability (Python tests; they read the node's memory, kill it, drive /clock): a 20,000 reads/s burst,
  # kill -9 during autosaves, sim time at 0 and jumping back, rosbag play --loop.
  add_rostest(test/tag_mapper_load.test DEPENDENCIES rfid_tag_mapper_node)
  add_rostest(test/tag_mapper_crash.test DEPENDENCIES rfid_tag_mapper_node)
  add_rostest(test/tag_mapper_time.test DEPENDENCIES rfid_tag_mapper_node)
  add_rostest(test/tag_mapper_loop.test DEPENDENCIES rfid_tag_mapper_node)
  # A moved tag: flagged on /rfid/tag_map and /diagnostics and re-mapped where it is read now.
  add_rostest(test/tag_mapper_moved.test DEPENDENCIES rfid_tag_mapper_node)
  # Issue 20: two live shards merged by tag_map_merger equal one mapper, tag for tag; the query service.
  add_rostest(test/tag_map_merger.test DEPENDENCIES rfid_tag_mapper_node tag_map_merger)
  add_rostest(test/tag_mapper_crash_shard.test DEPENDENCIES rfid_tag_mapper_node)
endif()

# libFuzzer target of the tag map loader (scripts/build.sh fuzz; scripts/fuzz.sh runs it).
rfid_add_fuzzer(fuzz_tag_map_file fuzz/fuzz_tag_map_file.cpp LIBS rfid_tag_mapper)
