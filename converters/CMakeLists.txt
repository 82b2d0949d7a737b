# converters: RobotCar logs and SemanticKITTI scans in, typed records, poses (world frame, INS,
# chained radar ground truth aligned with Ceres), point clouds and the one PLY / PCD / PNG writer out.
# No PCL or Ceres in the public headers; PCL I/O is confined to src/pcd_writer.cc, Ceres to
# src/gt_alignment.cc.
add_library(steadymap_converters
  src/extrinsics.cc
  src/gps.cc
  src/ground_truth.cc
  src/gt_alignment.cc
  src/ins.cc
  src/ins_poses.cc
  src/pcd_writer.cc
  src/ply_io.cc
  src/png_write.cc
  src/point_cloud.cc
  src/point_sink.cc
  src/radar_odometry.cc
  src/semantickitti.cc
  src/sweep.cc
  src/text_reader.cc
  src/timestamps.cc
  src/traversal.cc
  src/velodyne_bin.cc
  src/velodyne_convert.cc
  src/velodyne_png.cc
  src/vo.cc)
add_library(steadymap::converters ALIAS steadymap_converters)
set_target_properties(steadymap_converters PROPERTIES EXPORT_NAME converters OUTPUT_NAME steadymap_converters)
target_include_directories(steadymap_converters PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(steadymap_converters PUBLIC steadymap::formats PRIVATE PNG::PNG Ceres::ceres)
# PCL's I/O for the one PCD writer, as SYSTEM headers so its warnings do not fail our build.
set_source_files_properties(src/pcd_writer.cc PROPERTIES COMPILE_OPTIONS "-Wno-pedantic")
target_include_directories(steadymap_converters SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(steadymap_converters PRIVATE ${PCL_IO_LIBRARIES} ${PCL_COMMON_LIBRARIES})
steadymap_target_options(steadymap_converters)
