# localizer: NDT-MCL on NDT-OM archives. What other projects embed: links only formats, Eigen, HDF5
# (through formats) and Threads. No PCL, Ceres, OctoMap, Boost or TBB here.
steadymap_add_library(localizer
  SOURCES
    src/measurement_model.cc
    src/motion_model.cc
    src/filter_phase.cc
    src/ndt_map_view.cc
    src/ndt_mcl.cc
    src/ndt_mcl_config.cc
    src/ndt_mcl_update.cc
    src/particles.cc
    src/pose_refinement.cc
    src/scan_ndt.cc
    src/status_tracker.cc
    src/worker_pool.cc
  PUBLIC_LINK steadymap::formats Eigen3::Eigen
  PRIVATE_LINK Threads::Threads)
