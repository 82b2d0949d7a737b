# mapper: the partition f_d (semantic label table + dynamic filter) and the NDT-OM builder with
# submap flushing and checkpoints. Public headers carry no PCL, Boost or TBB.
add_library(steadymap_mapper
  src/block_map.cc
  src/checkpoint.cc
  src/cluster_motion.cc
  src/cluster_tracker.cc
  src/clustering.cc
  src/free_space.cc
  src/ground_segmentation.cc
  src/label_table.cc
  src/mapper_config.cc
  src/ndt_om_builder.cc
  src/ndt_om_carve.cc
  src/ndt_om_scan.cc
  src/partition.cc)
add_library(steadymap::mapper ALIAS steadymap_mapper)
target_include_directories(steadymap_mapper PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(steadymap_mapper
  PUBLIC steadymap::formats
  PRIVATE yaml-cpp TBB::tbb Boost::serialization Threads::Threads)
target_compile_definitions(steadymap_mapper PRIVATE
  STEADYMAP_MAPPER_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config")
# The build pipeline (steadymap build) reads traversals through the converters.
if(TARGET steadymap_converters)
  target_sources(steadymap_mapper PRIVATE
    src/build_metadata.cc
    src/build_plan.cc
    src/map_build.cc
    src/partition_score.cc
    src/scan_preparer.cc
    src/tile_schedule.cc)
  target_link_libraries(steadymap_mapper PRIVATE steadymap::converters nlohmann_json::nlohmann_json)
  target_compile_definitions(steadymap_mapper PUBLIC STEADYMAP_MAPPER_PIPELINE)
endif()
steadymap_target_options(steadymap_mapper)
