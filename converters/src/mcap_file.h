#pragma once
// The one pass over an MCAP file (source_mcap.cc): every record checked (the library's parser,
// plus each chunk's compression and the CRC of its uncompressed records), the topics with their
// message types and counts, the messages' places in the file, and the tf tree. Errors name the
// file and the record (its byte offset).
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "steadymap/converters/ros2_messages.h"
#include "steadymap/formats/core/pose.h"

namespace steadymap::detail {

struct BagMessage {
  std::uint64_t ordinal = 0;        ///< index among its topic's messages
  std::uint64_t log_time_ns = 0;
  std::uint64_t record_offset = 0;  ///< the message record, or its chunk record, in the file
  std::optional<std::uint64_t> in_chunk;  ///< the message's offset within its chunk's records
  ros2::Time header_stamp;          ///< PointCloud2 only
  std::string frame_id;             ///< PointCloud2 only
  std::vector<std::uint8_t> data;   ///< the CDR bytes of small messages (Odometry); empty for clouds
};

/// One moving frame of /tf: its parent and its poses T_parent_child (project frames, z down).
struct TfEdge {
  std::string parent;
  std::vector<StampedPose> poses;
};

struct BagIndex {
  std::string path;
  std::map<std::string, std::string> types;                  ///< topic → message type
  std::map<std::string, std::vector<BagMessage>> messages;  ///< topic → its messages in file order
  /// /tf_static: child → (parent, T_parent_child), project frames.
  std::map<std::string, std::pair<std::string, Eigen::Isometry3d>> static_parent;
  std::map<std::string, TfEdge> dynamic;  ///< /tf: child → edge
  std::map<std::string, std::map<std::string, std::string>> metadata;  ///< metadata records by name
  /// "topic (type, N messages), …", for messages that list what the bag holds.
  std::string contents() const;
};

/// A ROS pose (z up, REP 103) in the project's frames: F · T · F (source.h).
Eigen::Isometry3d from_ros(const Eigen::Vector3d& t, const Eigen::Quaterniond& q);

/// Reads and checks `path` (InputError naming the file and record on any fault).
BagIndex index_bag(const std::string& path);
/// The CDR bytes of message `m` (read again from its chunk).
std::vector<std::uint8_t> read_message(const BagIndex& bag, const BagMessage& m);

}  // namespace steadymap::detail
