// The MCAP library's implementation lives in this translation unit (MCAP_IMPLEMENTATION).
#define MCAP_IMPLEMENTATION
#include <mcap/mcap.hpp>

#include "mcap_file.h"

#include <cstdio>
#include <cstring>
#include <memory>

#include "steadymap/converters/source.h"
#include "steadymap/formats/core/error.h"

namespace steadymap::detail {
namespace {

constexpr std::size_t kMagicSize = sizeof(mcap::Magic);

struct File {
  explicit File(const std::string& path) : f(std::fopen(path.c_str(), "rb")) {
    if (!f) throw InputError(located(path, "", "cannot open the bag"));
  }
  ~File() { std::fclose(f); }
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  std::FILE* f;
};

std::string at(std::uint64_t offset, const char* what) { return std::string(what) + " at byte " + std::to_string(offset); }

/// The chunk's records uncompressed (for its CRC).
void check_chunk(const std::string& path, const mcap::Chunk& chunk, std::uint64_t offset) {
  std::unique_ptr<mcap::ICompressedReader> reader;
  if (chunk.compression.empty()) reader = std::make_unique<mcap::BufferReader>();
  else if (chunk.compression == "zstd") reader = std::make_unique<mcap::ZStdReader>();
  else if (chunk.compression == "lz4") reader = std::make_unique<mcap::LZ4Reader>();
  else throw InputError(located(path, at(offset, "chunk"), "expected the compression zstd, lz4 or none, found " + quote_input(chunk.compression)));
  reader->reset(chunk.records, chunk.compressedSize, chunk.uncompressedSize);
  std::byte* data = nullptr;
  const std::uint64_t n = reader->read(&data, 0, chunk.uncompressedSize);
  if (!reader->status().ok() || n != chunk.uncompressedSize) {
    throw InputError(located(path, at(offset, "chunk"), "expected " + std::to_string(chunk.uncompressedSize) + " bytes of " +
                                                            (chunk.compression.empty() ? "records" : chunk.compression + " records") + ", found " +
                                                            (reader->status().ok() ? std::to_string(n) + " bytes" : reader->status().message)));
  }
  if (chunk.uncompressedCrc == 0) return;  // the writer computed none
  const std::uint32_t crc = mcap::internal::crc32Final(mcap::internal::crc32Update(mcap::internal::CRC32_INIT, data, n));
  if (crc != chunk.uncompressedCrc) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "expected the records' CRC-32 %08x, found %08x", chunk.uncompressedCrc, crc);
    throw InputError(located(path, at(offset, "chunk"), buf));
  }
}

}  // namespace

Eigen::Isometry3d from_ros(const Eigen::Vector3d& t, const Eigen::Quaterniond& q) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = t;
  const Eigen::Isometry3d F = z_up_to_z_down();
  return F * T * F;
}

std::string BagIndex::contents() const {
  std::string out;
  for (const auto& [topic, type] : types) {
    out += (out.empty() ? "" : ", ") + topic + " (" + type + ", " + std::to_string(messages.at(topic).size()) + " messages)";
  }
  return out.empty() ? "no topics" : out;
}

BagIndex index_bag(const std::string& path) {
  File file(path);
  mcap::FileReader readable(file.f);
  const std::uint64_t size = readable.size();
  std::byte* bytes = nullptr;
  if (size < 2 * kMagicSize || readable.read(&bytes, 0, kMagicSize) != kMagicSize || std::memcmp(bytes, mcap::Magic, kMagicSize) != 0) {
    throw InputError(located(path, "header", "expected the MCAP magic \\x89MCAP0\\r\\n at byte 0, found a file of " + std::to_string(size) + " bytes without it"));
  }
  if (readable.read(&bytes, size - kMagicSize, kMagicSize) != kMagicSize || std::memcmp(bytes, mcap::Magic, kMagicSize) != 0) {
    throw InputError(located(path, at(size - kMagicSize, "end"), "expected the MCAP magic that closes a complete file, found other bytes (a truncated file)"));
  }
  BagIndex bag;
  bag.path = path;
  std::map<mcap::SchemaId, std::string> schemas;
  std::map<mcap::ChannelId, std::string> topics;
  mcap::TypedRecordReader reader(readable, kMagicSize, size - kMagicSize);
  reader.onSchema = [&](const mcap::SchemaPtr s, mcap::ByteOffset, std::optional<mcap::ByteOffset>) { schemas[s->id] = s->name; };
  reader.onChannel = [&](const mcap::ChannelPtr c, mcap::ByteOffset offset, std::optional<mcap::ByteOffset>) {
    const auto s = schemas.find(c->schemaId);
    if (c->messageEncoding != "cdr") {
      throw InputError(located(path, at(offset, ("channel " + c->topic).c_str()), "expected the message encoding cdr (ROS 2), found " + quote_input(c->messageEncoding)));
    }
    topics[c->id] = c->topic;
    bag.types[c->topic] = s == schemas.end() ? "unknown" : s->second;
    bag.messages[c->topic];
  };
  reader.onMetadata = [&](const mcap::Metadata& m, mcap::ByteOffset) {
    bag.metadata[m.name] = std::map<std::string, std::string>(m.metadata.begin(), m.metadata.end());
  };
  reader.onChunk = [&](const mcap::Chunk& chunk, mcap::ByteOffset offset) { check_chunk(path, chunk, offset); };
  reader.onMessage = [&](const mcap::Message& m, mcap::ByteOffset offset, std::optional<mcap::ByteOffset> in_chunk) {
    const auto t = topics.find(m.channelId);
    if (t == topics.end()) throw InputError(located(path, at(offset, "message"), "expected a channel record before its messages, found channel " + std::to_string(m.channelId) + " unknown"));
    std::vector<BagMessage>& list = bag.messages[t->second];
    BagMessage b;
    b.ordinal = list.size();
    b.log_time_ns = m.logTime;
    b.record_offset = offset;
    b.in_chunk = in_chunk;
    const std::string& type = bag.types[t->second];
    const auto* data = reinterpret_cast<const std::uint8_t*>(m.data);
    const std::string where = "topic " + t->second + ", message " + std::to_string(b.ordinal) + " (" + at(offset, in_chunk ? "chunk" : "record") + ")";
    try {
      if (type == "sensor_msgs/msg/PointCloud2") {
        const ros2::PointCloud2 c = ros2::decode_point_cloud2(data, m.dataSize);
        const std::uint64_t need = static_cast<std::uint64_t>(c.row_step) * c.height;
        if (c.data.size() < need) {
          throw InputError("sensor_msgs/msg/PointCloud2: expected data of row_step × height = " + std::to_string(need) + " bytes, found " + std::to_string(c.data.size()));
        }
        b.header_stamp = c.header.stamp;
        b.frame_id = c.header.frame_id;
      } else if (type == "nav_msgs/msg/Odometry") {
        b.data.assign(data, data + m.dataSize);
        (void)ros2::decode_odometry(data, m.dataSize);
      } else if (type == "tf2_msgs/msg/TFMessage") {
        const bool is_static = t->second == "/tf_static";
        for (const ros2::TransformStamped& ts : ros2::decode_tf_message(data, m.dataSize).transforms) {
          const Eigen::Isometry3d T = from_ros(ts.translation, ts.rotation);
          if (is_static) {
            bag.static_parent[ts.child_frame_id] = {ts.header.frame_id, T};
            continue;
          }
          TfEdge& e = bag.dynamic[ts.child_frame_id];
          const Timestamp s = ros2::to_microseconds(ts.header.stamp);
          if (e.parent.empty()) e.parent = ts.header.frame_id;
          if (e.parent != ts.header.frame_id) {
            throw InputError("tf2_msgs/msg/TFMessage: expected one parent of '" + ts.child_frame_id + "', found '" + e.parent + "' and '" + ts.header.frame_id + "'");
          }
          if (!e.poses.empty() && s < e.poses.back().stamp_us) {
            throw InputError("tf2_msgs/msg/TFMessage: expected the transforms of '" + ts.child_frame_id + "' in time order, found " + std::to_string(s) +
                             " after " + std::to_string(e.poses.back().stamp_us));
          }
          if (e.poses.empty() || s > e.poses.back().stamp_us) e.poses.push_back({s, T});
        }
      }
    } catch (const InputError& e) {
      throw InputError(located(path, where, e.what()));
    }
    list.push_back(std::move(b));
  };
  while (reader.next()) {
    if (!reader.status().ok()) break;
  }
  if (!reader.status().ok()) {
    throw InputError(located(path, at(reader.offset(), "record"), "expected a valid MCAP record, found: " + reader.status().message));
  }
  return bag;
}

std::vector<std::uint8_t> read_message(const BagIndex& bag, const BagMessage& m) {
  File file(bag.path);
  mcap::FileReader readable(file.f);
  mcap::TypedRecordReader reader(readable, m.record_offset);
  std::vector<std::uint8_t> out;
  bool found = false;
  reader.onMessage = [&](const mcap::Message& msg, mcap::ByteOffset, std::optional<mcap::ByteOffset> in_chunk) {
    if (found || in_chunk != m.in_chunk) return;
    const auto* data = reinterpret_cast<const std::uint8_t*>(msg.data);
    out.assign(data, data + msg.dataSize);
    found = true;
  };
  while (!found && reader.next()) {
    if (!reader.status().ok()) break;
  }
  if (!found) throw InputError(located(bag.path, at(m.record_offset, "record"), "expected the message read when the bag was opened, found none (the file changed?)"));
  return out;
}

}  // namespace steadymap::detail
