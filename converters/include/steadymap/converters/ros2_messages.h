#pragma once
// The three ROS 2 messages a lidar bag holds, as CDR (XCDR1, the encoding rosbag2 writes into MCAP):
// sensor_msgs/msg/PointCloud2, nav_msgs/msg/Odometry and tf2_msgs/msg/TFMessage. Decoded and encoded
// once, here; the bag reader and writer (source_mcap.cc, bag_writer.h) use nothing else.
// CDR: a 4-byte encapsulation header (0x00 0x01: little endian, 0x00 0x00: big endian, then two
// option bytes), then the fields in declaration order, each primitive aligned to its size (at most
// 8) counted from the end of the header; a string is a uint32 length that counts its NUL, the bytes
// and the NUL; a sequence a uint32 count and its elements; a fixed array its elements only.
// Frames are ROS's (REP 103: x forward, y left, z up); the readers convert them (source.h).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace steadymap::ros2 {

struct Time {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
};
struct Header {
  Time stamp;
  std::string frame_id;
};

/// sensor_msgs/msg/PointField datatypes.
enum PointFieldType : std::uint8_t { kInt8 = 1, kUint8 = 2, kInt16 = 3, kUint16 = 4, kInt32 = 5, kUint32 = 6, kFloat32 = 7, kFloat64 = 8 };
/// Bytes of one value of a datatype, 0 for an unknown one.
std::size_t point_field_size(std::uint8_t datatype);

struct PointField {
  std::string name;
  std::uint32_t offset = 0;  ///< bytes from the start of a point
  std::uint8_t datatype = kFloat32;
  std::uint32_t count = 1;
};
struct PointCloud2 {
  Header header;
  std::uint32_t height = 1, width = 0;
  std::vector<PointField> fields;
  bool is_bigendian = false;  ///< the byte order of `data` (independent of the CDR's)
  std::uint32_t point_step = 0, row_step = 0;
  std::vector<std::uint8_t> data;
  bool is_dense = true;
};

struct Pose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< on the wire x, y, z, w
};
/// nav_msgs/msg/Odometry: the pose of child_frame_id in header.frame_id.
struct Odometry {
  Header header;
  std::string child_frame_id;
  Pose pose;
  std::array<double, 36> pose_covariance{};
  Eigen::Vector3d linear = Eigen::Vector3d::Zero(), angular = Eigen::Vector3d::Zero();  ///< twist, in child_frame_id
  std::array<double, 36> twist_covariance{};
};
/// geometry_msgs/msg/TransformStamped: the pose of child_frame_id in header.frame_id.
struct TransformStamped {
  Header header;
  std::string child_frame_id;
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
};
struct TFMessage {
  std::vector<TransformStamped> transforms;
};

/// Decoders: InputError "<what>: expected …, found …" (naming the field and byte offset) when the
/// bytes are short, the header is not CDR, or a length runs past the end. The caller prefixes the
/// file and record.
PointCloud2 decode_point_cloud2(const std::uint8_t* bytes, std::size_t size);
Odometry decode_odometry(const std::uint8_t* bytes, std::size_t size);
TFMessage decode_tf_message(const std::uint8_t* bytes, std::size_t size);
/// Encoders (little-endian CDR).
std::vector<std::uint8_t> encode(const PointCloud2& message);
std::vector<std::uint8_t> encode(const Odometry& message);
std::vector<std::uint8_t> encode(const TFMessage& message);

/// The message definitions (ros2msg, with their dependencies) for a bag's schema records.
extern const char* const kPointCloud2Definition;
extern const char* const kOdometryDefinition;
extern const char* const kTFMessageDefinition;

/// µs since the epoch ↔ ROS time (floor: 1.5 µs before the epoch is sec −1, nanosec 999998500).
std::int64_t to_microseconds(const Time& t);
Time from_microseconds(std::int64_t us);

}  // namespace steadymap::ros2
