#pragma once
// A sequence written as a ROS 2 bag in MCAP (`steadymap export-bag`), for rviz2 or Foxglove and
// for tests: /points (sensor_msgs/msg/PointCloud2 in the sensor frame: x y z intensity float32,
// ring uint16 and time float64 [s from the stamp] where the scans have them), /ground_truth
// (nav_msgs/msg/Odometry "map" → the sensor frame: the source's poses at the sensor), /odom
// (nav_msgs/msg/Odometry "odom" → "odom_body": its odometry's body) with /tf "odom" → "odom_body"
// at the same stamps and /tf_static "odom_body" → the sensor frame. Frames are ROS's (z up):
// points and poses are converted from the project's z-down frames (source.h). A georeferenced world
// (RobotCar) goes into the metadata record steadymap.world_frame (utm_zone, northing, easting,
// down, roll, pitch, yaw, origin_stamp_us, source), so that maps of the bag and of the source share
// their frame. Written atomically.
#include <string>

#include "steadymap/converters/source.h"

namespace steadymap {

struct BagWriteOptions {
  std::string compression = "zstd";  ///< chunk compression: zstd, lz4 or none
  PoseOptions poses;                 ///< the source's poses asked for (/ground_truth)
};

struct BagWriteSummary {
  std::size_t scans = 0, poses = 0, odometry = 0;
};

/// InputError on a bad compression name or the source's own errors; nothing is left at `path` then.
BagWriteSummary write_bag(const Source& source, const std::string& path, const BagWriteOptions& options);

}  // namespace steadymap
