# pipeline: the jobs that wire the modules together, what the CLI's build, partition-score and
# localize commands call:
#  - build a map from traversals (plan, scan preparation, checkpoints, metadata; MapBuilder);
#  - score the partition f_d of a simulated traversal against its truth;
#  - localise a traversal in a map (the paper's four methods, ATE against a reference);
# with the sensor trajectory T_world_sensor(t) they share.
# localize: what an embedding program needs around NdtMcl, installed with it: the localize config
# loader (localize_config.h, with scan_config.h) and the four methods' point filters
# (localize_method.h). Links the partition, not the map builder.
steadymap_add_library(localize
  SOURCES
    src/localize_config.cc
    src/localize_method.cc
    src/scan_config.cc
  PUBLIC_LINK steadymap::formats steadymap::partition steadymap::localizer
  PRIVATE_LINK yaml-cpp)

steadymap_add_library(pipeline
  SOURCES
    src/auto_label_score.cc
    src/build_metadata.cc
    src/build_plan.cc
    src/checkpoint.cc
    src/labels.cc
    src/localize_job.cc
    src/map_distance.cc
    src/map_build.cc
    src/map_merge.cc
    src/odometry_noise.cc
    src/mapper_config.cc
    src/partition_score.cc
    src/scan_preparer.cc
  PUBLIC_LINK steadymap::formats steadymap::converters steadymap::partition steadymap::ndt_om steadymap::localizer
    steadymap::localize
  PRIVATE_LINK yaml-cpp nlohmann_json::nlohmann_json Boost::serialization Threads::Threads)
