# partition: the partition f_d of the paper (§IV–V), a dynamic class per lidar point from the
# semantic filter (label table) and the dynamic filter (ground, clustering, tracking).
steadymap_add_library(partition
  SOURCES
    src/cluster_motion.cc
    src/cluster_tracker.cc
    src/clustering.cc
    src/ground_segmentation.cc
    src/label_table.cc
    src/partition.cc
  PUBLIC_LINK steadymap::formats
  PRIVATE_LINK yaml-cpp)
