# localizer: NDT-MCL on NDT-OM archives. What other projects embed: links only formats, Eigen, HDF5
# (through formats) and Threads. No PCL, Ceres, OctoMap, Boost or TBB here.
steadymap_add_library(localizer
  SOURCES
    src/cell_bricks.cc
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
    src/score_kernel.cc
    src/status_tracker.cc
    src/worker_pool.cc
  PUBLIC_LINK steadymap::formats Eigen3::Eigen
  PRIVATE_LINK Threads::Threads)
# The score kernel and the scoring it replaces must give the same bits (score_kernel.h): no
# contraction of a·b + c into an FMA, whatever flags a build adds. The kernel's helpers pass 32-byte
# vectors by value but are always inlined, so no call crosses the ABI GCC warns about (-Wpsabi).
set_source_files_properties(src/measurement_model.cc PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
set_source_files_properties(src/score_kernel.cc PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-Wno-psabi")
