# ndt_om: the NDT-OM map builder (scan cells, free-space carving, block map, submaps to take out).
steadymap_add_library(ndt_om
  SOURCES
    src/block_map.cc
    src/map_builder.cc
    src/map_merge.cc
    src/free_space.cc
    src/ndt_om_builder.cc
    src/ndt_om_carve.cc
    src/ndt_om_scan.cc
  PUBLIC_LINK steadymap::formats
  PRIVATE_LINK TBB::tbb Threads::Threads)
