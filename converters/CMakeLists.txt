# converters: RobotCar logs and SemanticKITTI scans in, typed records, poses (world frame, INS,
# chained radar ground truth aligned with Ceres), point clouds and the one PLY / PCD / PNG writer out.
# No PCL or Ceres in the public headers; PCL I/O (the PCD writer and reader) is confined to src/pcd_io.cc, Ceres to
# src/gt_alignment.cc.
# ROS 2 bags: foxglove's MCAP library (third_party/mcap, header-only; its implementation in
# src/mcap_file.cc) with zstd and lz4 chunks (Debian: libzstd-dev, liblz4-dev).
find_library(STEADYMAP_ZSTD_LIBRARY NAMES zstd REQUIRED)
find_library(STEADYMAP_LZ4_LIBRARY NAMES lz4 REQUIRED)
steadymap_add_library(converters
  SOURCES
    src/bag_writer.cc
    src/extrinsics.cc
    src/gps.cc
    src/ground_truth.cc
    src/gt_alignment.cc
    src/ins.cc
    src/ins_poses.cc
    src/mcap_file.cc
    src/pcd_io.cc
    src/ply_io.cc
    src/png_write.cc
    src/point_cloud.cc
    src/point_sink.cc
    src/pose_source.cc
    src/radar_odometry.cc
    src/ros2_messages.cc
    src/semantickitti.cc
    src/source.cc
    src/source_formats.cc
    src/source_kitti.cc
    src/source_mcap.cc
    src/source_pcd.cc
    src/source_robotcar.cc
    src/source_identity.cc
    src/sensor_trajectory.cc
    src/sweep.cc
    src/text_reader.cc
    src/timestamps.cc
    src/traversal.cc
    src/truth.cc
    src/velodyne_bin.cc
    src/velodyne_convert.cc
    src/velodyne_png.cc
    src/vo.cc
  PUBLIC_LINK steadymap::formats
  PRIVATE_LINK PNG::PNG Ceres::ceres ${PCL_IO_LIBRARIES} ${PCL_COMMON_LIBRARIES} ${STEADYMAP_ZSTD_LIBRARY} ${STEADYMAP_LZ4_LIBRARY})
# PCL's I/O for the one PCD writer, as SYSTEM headers so its warnings do not fail our build.
set_source_files_properties(src/pcd_io.cc PROPERTIES COMPILE_OPTIONS "-Wno-pedantic")
target_include_directories(steadymap_converters SYSTEM PRIVATE ${PCL_INCLUDE_DIRS} ${PROJECT_SOURCE_DIR}/third_party/mcap/include)
