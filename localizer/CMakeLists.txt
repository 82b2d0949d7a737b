# localizer: NDT-MCL on NDT-OM archives. What other projects embed: links only formats, Eigen, HDF5
# (through formats) and Threads. No PCL, Ceres, OctoMap, Boost or TBB here.
add_library(steadymap_localizer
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
  src/worker_pool.cc)
add_library(steadymap::localizer ALIAS steadymap_localizer)
set_target_properties(steadymap_localizer PROPERTIES EXPORT_NAME localizer OUTPUT_NAME steadymap_localizer)
target_include_directories(steadymap_localizer PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(steadymap_localizer PUBLIC steadymap::formats Eigen3::Eigen PRIVATE Threads::Threads)
steadymap_target_options(steadymap_localizer)
