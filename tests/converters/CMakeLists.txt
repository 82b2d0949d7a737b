steadymap_add_test(converters_tests
  SOURCES bag_test.cc ground_truth_test.cc gt_alignment_test.cc poses_test.cc reader_limits_test.cc readers_test.cc ros2_messages_test.cc self_consistency_test.cc semantickitti_test.cc source_test.cc
          traversal_test.cc velodyne_test.cc
  LIBS steadymap::converters PNG::PNG)
# bag_test.cc writes a broken bag with the vendored MCAP writer (its implementation is in converters).
target_include_directories(converters_tests SYSTEM PRIVATE ${PROJECT_SOURCE_DIR}/third_party/mcap/include)

add_test(NAME converters_cli
  COMMAND ${CMAKE_COMMAND} -DSTEADYMAP=$<TARGET_FILE:steadymap>
          "-DSAMPLE=${STEADYMAP_SHARED_DATA}/oxford_radar_robotcar_2019-01-10-14-36-48-partial"
          "-DGT_ONLY=${STEADYMAP_SHARED_DATA}/oxford_radar_robotcar_2019-01-10-11-46-21_gt"
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/converters_cli -P ${CMAKE_CURRENT_SOURCE_DIR}/converters_cli.cmake)
