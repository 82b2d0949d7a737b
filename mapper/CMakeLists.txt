# mapper: the two libraries that turn classified lidar points into a map, one folder each.
#  - partition/: the partition f_d (semantic label table, ground, clustering, tracking, cluster
#    motion; semantic + dynamic filters). What `steadymap localize` needs of the mapper.
#  - ndt_om/: the NDT-OM builder (scan cells, free-space carving, block map, submaps).
# Public headers carry no PCL, Boost or TBB.
add_subdirectory(partition)
add_subdirectory(ndt_om)
