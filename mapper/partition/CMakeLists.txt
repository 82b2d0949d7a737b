# partition: the partition f_d of the paper (§IV–V), a dynamic class per lidar point from the
# semantic filter (label table) and the dynamic filter (ground, clustering, tracking); the auto
# labeller (labels from geometry, for traversals without a segmentation network's labels).
steadymap_add_library(partition
  SOURCES
    src/auto_labels.cc
    src/cluster_motion.cc
    src/cluster_shape.cc
    src/cluster_tracker.cc
    src/clustering.cc
    src/footprint.cc
    src/ground_segmentation.cc
    src/label_table.cc
    src/partition.cc
    src/label_agreement.cc
  PUBLIC_LINK steadymap::formats
  PRIVATE_LINK yaml-cpp)
