#include "steadymap/converters/bag_writer.h"

#include <cstdio>
#include <cstring>

#include <mcap/writer.hpp>

#include "steadymap/converters/ros2_messages.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/formats/util/atomic_file.h"

namespace steadymap {
namespace {

/// A project (z-down) pose as a ROS one: F · T · F.
void to_ros(const Eigen::Isometry3d& T_project, Eigen::Vector3d* t, Eigen::Quaterniond* q) {
  const Eigen::Isometry3d F = z_up_to_z_down();
  const Eigen::Isometry3d T = F * T_project * F;
  *t = T.translation();
  *q = Eigen::Quaterniond(T.linear());
}

ros2::PointCloud2 cloud_message(const VelodyneScan& scan, const std::string& frame) {
  ros2::PointCloud2 c;
  c.header = {ros2::from_microseconds(scan.stamp_us), frame};
  c.fields = {{"x", 0, ros2::kFloat32, 1}, {"y", 4, ros2::kFloat32, 1}, {"z", 8, ros2::kFloat32, 1}, {"intensity", 12, ros2::kFloat32, 1}};
  std::uint32_t step = 16;
  const bool ring = !scan.ring.empty(), time = !scan.point_stamps_us.empty();
  if (ring) c.fields.push_back({"ring", step, ros2::kUint16, 1}), step += 2;
  if (time) c.fields.push_back({"time", step, ros2::kFloat64, 1}), step += 8;
  c.width = static_cast<std::uint32_t>(scan.size());
  c.point_step = step;
  c.row_step = step * c.width;
  c.data.resize(static_cast<std::size_t>(c.row_step));
  for (std::size_t i = 0; i < scan.size(); ++i) {
    std::uint8_t* p = c.data.data() + i * step;
    const Eigen::Vector3f& q = scan.points_sensor[i];
    const float v[4] = {q.x(), -q.y(), -q.z(), scan.intensity[i]};  // ROS: y left, z up
    std::memcpy(p, v, 16);
    if (ring) {
      const std::uint16_t r = scan.ring[i];
      std::memcpy(p + 16, &r, 2);
    }
    if (time) {
      const double s = static_cast<double>(scan.point_stamps_us[i] - scan.stamp_us) / 1e6;
      std::memcpy(p + (ring ? 18 : 16), &s, 8);
    }
  }
  return c;
}

ros2::Odometry odometry_message(Timestamp stamp, const Eigen::Isometry3d& T, const std::string& frame, const std::string& child) {
  ros2::Odometry o;
  o.header = {ros2::from_microseconds(stamp), frame};
  o.child_frame_id = child;
  to_ros(T, &o.pose.position, &o.pose.orientation);
  return o;
}

ros2::TransformStamped transform(Timestamp stamp, const Eigen::Isometry3d& T, const std::string& frame, const std::string& child) {
  ros2::TransformStamped t;
  t.header = {ros2::from_microseconds(stamp), frame};
  t.child_frame_id = child;
  to_ros(T, &t.translation, &t.rotation);
  return t;
}

class Bag {
 public:
  Bag(const std::string& path, mcap::Compression compression) : path_(path) {
    mcap::McapWriterOptions o("ros2");
    o.compression = compression;
    o.chunkSize = 1 << 20;
    const mcap::Status s = writer_.open(path, o);
    if (!s.ok()) throw InputError(located(path, "", "cannot write the bag: " + s.message));
  }
  ~Bag() { writer_.close(); }
  Bag(const Bag&) = delete;
  Bag& operator=(const Bag&) = delete;

  mcap::ChannelId channel(const std::string& topic, const char* type, const char* definition) {
    mcap::Schema schema(type, "ros2msg", definition);
    writer_.addSchema(schema);
    mcap::Channel channel(topic, "cdr", schema.id);
    writer_.addChannel(channel);
    return channel.id;
  }
  void metadata(const std::string& name, const mcap::KeyValueMap& values) {
    const mcap::Status s = writer_.write(mcap::Metadata{name, values});
    if (!s.ok()) throw InputError(located(path_, "", "cannot write the bag: " + s.message));
  }
  void write(mcap::ChannelId channel, Timestamp stamp_us, const std::vector<std::uint8_t>& bytes) {
    mcap::Message m;
    m.channelId = channel;
    m.sequence = 0;
    m.logTime = m.publishTime = static_cast<mcap::Timestamp>(stamp_us) * 1000;
    m.data = reinterpret_cast<const std::byte*>(bytes.data());
    m.dataSize = bytes.size();
    const mcap::Status s = writer_.write(m);
    if (!s.ok()) throw InputError(located(path_, "", "cannot write the bag: " + s.message));
  }

 private:
  std::string path_;
  mcap::McapWriter writer_;
};

mcap::Compression compression_of(const std::string& name) {
  if (name == "zstd") return mcap::Compression::Zstd;
  if (name == "lz4") return mcap::Compression::Lz4;
  if (name == "none") return mcap::Compression::None;
  throw InputError("--compression: expected zstd, lz4 or none, found " + quote_input(name));
}

}  // namespace

BagWriteSummary write_bag(const Source& source, const std::string& path, const BagWriteOptions& options) {
  const mcap::Compression compression = compression_of(options.compression);
  const SourcePoses poses = source.ground_truth(options.poses);
  const bool has_odometry = source.has_odometry();
  const SourcePoses odometry = has_odometry ? source.odometry(options.poses) : SourcePoses{};
  const std::string sensor = source.sensor_frame();
  const WorldFrame world = options.poses.world ? *options.poses.world : source.world_frame();
  BagWriteSummary summary;
  write_atomically(path, [&](const std::string& tmp) {
    Bag bag(tmp, compression);
    if (!world.utm_zone.empty()) {  // the georeference, so that maps of the bag are those of the source
      const auto text = [](double v) {
        char buf[40];
        std::snprintf(buf, sizeof buf, "%.17g", v);
        return std::string(buf);
      };
      bag.metadata("steadymap.world_frame", {{"utm_zone", world.utm_zone}, {"northing", text(world.origin_ned.x())}, {"easting", text(world.origin_ned.y())},
                                             {"down", text(world.origin_ned.z())}, {"roll", text(world.origin_rpy.x())}, {"pitch", text(world.origin_rpy.y())},
                                             {"yaw", text(world.origin_rpy.z())}, {"origin_stamp_us", std::to_string(world.origin_stamp_us)},
                                             {"source", world.source}});
    }
    const mcap::ChannelId points = bag.channel("/points", "sensor_msgs/msg/PointCloud2", ros2::kPointCloud2Definition);
    const mcap::ChannelId truth = bag.channel("/ground_truth", "nav_msgs/msg/Odometry", ros2::kOdometryDefinition);
    const mcap::ChannelId tf_static = bag.channel("/tf_static", "tf2_msgs/msg/TFMessage", ros2::kTFMessageDefinition);
    const Trajectory at_scans = poses.at(source.stamps());
    for (const StampedPose& p : at_scans.poses()) {
      bag.write(truth, p.stamp_us, ros2::encode(odometry_message(p.stamp_us, p.T_world_body, "map", sensor)));
      ++summary.poses;
    }
    if (has_odometry) {
      const mcap::ChannelId odom = bag.channel("/odom", "nav_msgs/msg/Odometry", ros2::kOdometryDefinition);
      const mcap::ChannelId tf = bag.channel("/tf", "tf2_msgs/msg/TFMessage", ros2::kTFMessageDefinition);
      const Trajectory& body = odometry.trajectory.T_world_body();
      ros2::TFMessage statics;
      statics.transforms.push_back(transform(body.first_stamp(), odometry.trajectory.T_body_sensor(), "odom_body", sensor));
      bag.write(tf_static, body.first_stamp(), ros2::encode(statics));
      for (const StampedPose& p : body.poses()) {
        bag.write(odom, p.stamp_us, ros2::encode(odometry_message(p.stamp_us, p.T_world_body, "odom", "odom_body")));
        bag.write(tf, p.stamp_us, ros2::encode(ros2::TFMessage{{transform(p.stamp_us, p.T_world_body, "odom", "odom_body")}}));
        ++summary.odometry;
      }
    }
    for (Timestamp s : source.stamps()) {
      bag.write(points, s, ros2::encode(cloud_message(source.read_scan(s), sensor)));
      ++summary.scans;
    }
  });
  return summary;
}

}  // namespace steadymap
