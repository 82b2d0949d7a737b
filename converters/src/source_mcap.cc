// The mcap reader behind Source (source.h, CONVENTIONS §2.4): a ROS 2 bag in MCAP (rosbag2's
// storage), read with foxglove's MCAP library (third_party/mcap). Scans: sensor_msgs/msg/PointCloud2
// (x y z, optional intensity, per-point time and ring, any field order, offsets and point step,
// either byte order); poses and odometry: nav_msgs/msg/Odometry, or /tf + /tf_static from the fixed
// frame to the lidar's frame. ROS frames (REP 103) are z up: points and poses are converted once,
// here, with F = diag(1, −1, −1) (source.h). The whole file is checked once when it is opened
// (records, chunk CRCs, compressions); scans are read back chunk by chunk.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>

#include "mcap_file.h"
#include "text_reader.h"
#include "steadymap/converters/ros2_messages.h"
#include "steadymap/converters/source.h"
#include "steadymap/formats/core/error.h"

namespace fs = std::filesystem;

namespace steadymap {
namespace {

using detail::BagIndex;
using detail::BagMessage;

constexpr const char* kCloudType = "sensor_msgs/msg/PointCloud2";
constexpr const char* kOdometryType = "nav_msgs/msg/Odometry";
constexpr const char* kWorldFrameRecord = "steadymap.world_frame";

using detail::from_ros;

/// One value of a PointCloud2 field as a double, in the cloud's byte order.
double field_value(const std::uint8_t* p, std::uint8_t type, bool big_endian) {
  std::uint8_t raw[8];
  const std::size_t n = ros2::point_field_size(type);
  std::memcpy(raw, p, n);
  if (big_endian) std::reverse(raw, raw + n);  // hosts are little endian (checked at build time)
  switch (type) {
    case ros2::kInt8: { std::int8_t v; std::memcpy(&v, raw, 1); return v; }
    case ros2::kUint8: return raw[0];
    case ros2::kInt16: { std::int16_t v; std::memcpy(&v, raw, 2); return v; }
    case ros2::kUint16: { std::uint16_t v; std::memcpy(&v, raw, 2); return v; }
    case ros2::kInt32: { std::int32_t v; std::memcpy(&v, raw, 4); return v; }
    case ros2::kUint32: { std::uint32_t v; std::memcpy(&v, raw, 4); return v; }
    case ros2::kFloat32: { float v; std::memcpy(&v, raw, 4); return v; }
    default: { double v; std::memcpy(&v, raw, 8); return v; }
  }
}

class McapSource final : public Source {
 public:
  McapSource(const std::string& path, const SourceOptions& o) : Source(path), bag_(detail::index_bag(path)) {
    cloud_topic_ = choose(o.cloud_topic, kCloudType, "--topic");
    for (const BagMessage& m : bag_.messages.at(cloud_topic_)) {
      const Timestamp stamp = ros2::to_microseconds(m.header_stamp);
      if (!stamps_.empty() && stamp <= stamps_.back()) {
        throw InputError(located(path, record(cloud_topic_, m), "expected scan stamps (header.stamp) increasing, found " + std::to_string(stamp) +
                                                              " after " + std::to_string(stamps_.back())));
      }
      stamps_.push_back(stamp);
      scans_.push_back(&m);
    }
    lidar_frame_ = scans_.front()->frame_id;
    poses_ = trajectory(o.poses_topic, o.fixed_frame, &poses_used_);
    odometry_ = o.odometry_topic.empty() || o.odometry_topic == o.poses_topic ? poses_ : trajectory(o.odometry_topic, o.fixed_frame, &odometry_used_);
    if (odometry_used_.empty()) odometry_used_ = poses_used_;
    for (const BagMessage* m : {scans_.front()}) compensated_ = !has_timing(decode(*m));
  }

  std::string format() const override { return "mcap"; }
  const std::vector<Timestamp>& stamps() const override { return stamps_; }
  std::string scan_path(Timestamp stamp) const override { return dir() + ": " + record(cloud_topic_, *scans_[index_of(stamp)]); }
  std::string sensor_frame() const override { return lidar_frame_; }
  VelodyneScan read_scan(Timestamp stamp) const override {
    const BagMessage& m = *scans_[index_of(stamp)];
    return to_scan(decode(m), stamp, m);
  }
  std::string labels_path(Timestamp) const override { return dir(); }
  bool has_labels(Timestamp) const override { return false; }
  std::vector<std::uint32_t> read_scan_labels(Timestamp, std::size_t) const override {
    throw InputError(located(dir(), "", "a bag holds no SemanticKITTI labels (use --labels auto or --labels DIR)"));
  }
  std::string label_file_name(Timestamp stamp) const override { return std::to_string(stamp) + ".label"; }
  bool has_poses() const override { return true; }
  bool has_odometry() const override { return true; }
  bool motion_compensated() const override { return compensated_; }
  /// The bag's map frame; georeferenced when the bag carries a steadymap.world_frame metadata
  /// record (export-bag writes the world frame of a RobotCar traversal there).
  WorldFrame world_frame() const override {
    WorldFrame w;
    const auto it = bag_.metadata.find(kWorldFrameRecord);
    if (it == bag_.metadata.end()) {
      w.source = "the bag's frame of " + dir() + " (not georeferenced)";
      return w;
    }
    const auto number = [&](const char* key) {
      const auto v = it->second.find(key);
      double x = 0;
      if (v == it->second.end() || !detail::parse_finite(v->second, &x)) {
        throw InputError(located(dir(), std::string("metadata ") + kWorldFrameRecord + ", key '" + key + "'", "expected a finite number, found " +
                                                               (v == it->second.end() ? std::string("no such key") : quote_input(v->second))));
      }
      return x;
    };
    w.origin_ned = Eigen::Vector3d(number("northing"), number("easting"), number("down"));
    w.origin_rpy = Eigen::Vector3d(number("roll"), number("pitch"), number("yaw"));
    w.T_ned_world = se3_from_xyzrpy(w.origin_ned.x(), w.origin_ned.y(), w.origin_ned.z(), w.origin_rpy.x(), w.origin_rpy.y(), w.origin_rpy.z());
    const auto zone = it->second.find("utm_zone");
    w.utm_zone = zone == it->second.end() ? "" : zone->second;
    w.origin_stamp_us = static_cast<Timestamp>(number("origin_stamp_us"));
    w.source = "bag " + dir() + " (metadata " + kWorldFrameRecord + ")";
    return w;
  }
  SourcePoses ground_truth(const PoseOptions& options) const override {
    if (options.poses != PoseSource::kGroundTruth) {
      throw InputError(located(dir(), "", std::string("--poses ") + to_string(options.poses) + " is for RobotCar-layout traversals; a bag's poses are its " +
                                              "odometry or tf (--poses-topic)"));
    }
    return poses(poses_, poses_used_);
  }
  SourcePoses odometry(const PoseOptions&) const override { return poses(odometry_, odometry_used_); }

 private:
  static std::string record(const std::string& topic, const BagMessage& m) {
    return "topic " + topic + ", message " + std::to_string(m.ordinal) + " (log time " + std::to_string(m.log_time_ns) + " ns)";
  }

  SourcePoses poses(const SensorTrajectory& t, const std::string& used) const {
    SourcePoses p;
    p.trajectory = t;
    p.name = used;
    p.description = used;
    p.sensor = lidar_frame_;
    p.report = "poses           " + used + "\n";
    return p;
  }

  /// The topic of `type` given (checked) or the only one; else the error lists what the bag holds.
  std::string choose(const std::string& given, const std::string& type, const std::string& option) const {
    std::vector<std::string> of_type;
    for (const auto& [topic, t] : bag_.types) {
      if (t == type) of_type.push_back(topic);
    }
    if (!given.empty()) {
      const auto it = bag_.types.find(given);
      if (it == bag_.types.end() || it->second != type || bag_.messages.at(given).empty()) {
        throw InputError(located(dir(), option + " " + given, "expected a topic of " + type + " with messages, found " +
                                                                  (it == bag_.types.end() ? "no such topic" : it->second + " (" + std::to_string(bag_.messages.at(given).size()) + " messages)") +
                                                                  "; the bag holds " + bag_.contents()));
      }
      return given;
    }
    if (of_type.size() != 1) {
      throw InputError(located(dir(), option, "expected one topic of " + type + " (or " + option + " TOPIC), found " + std::to_string(of_type.size()) +
                                                  "; the bag holds " + bag_.contents()));
    }
    return of_type.front();
  }

  /// The lidar's poses from an Odometry topic (its child frame to the lidar through /tf_static)
  /// or, with "tf" (or no Odometry topic), from /tf + /tf_static.
  SensorTrajectory trajectory(const std::string& topic, const std::string& fixed_frame, std::string* used) const {
    std::size_t odometry_topics = 0;
    for (const auto& [name, t] : bag_.types) odometry_topics += t == kOdometryType;
    if (topic == "tf" || (topic.empty() && odometry_topics == 0)) return from_tf(fixed_frame, used);
    const std::string chosen = choose(topic, kOdometryType, "--poses-topic");
    std::vector<StampedPose> body;
    std::string child, frame;
    for (const BagMessage& m : bag_.messages.at(chosen)) {
      const ros2::Odometry o = ros2::decode_odometry(m.data.data(), m.data.size());
      if (child.empty()) child = o.child_frame_id, frame = o.header.frame_id;
      const Timestamp s = ros2::to_microseconds(o.header.stamp);
      if (!body.empty() && s <= body.back().stamp_us) {
        throw InputError(located(dir(), record(chosen, m), "expected header.stamp increasing, found " + std::to_string(s) + " after " + std::to_string(body.back().stamp_us)));
      }
      body.push_back({s, from_ros(o.pose.position, o.pose.orientation)});
    }
    const Eigen::Isometry3d T_child_lidar = static_path(child, lidar_frame_, "the Odometry's child frame '" + child + "'");
    *used = "nav_msgs/Odometry " + chosen + " of " + dir() + " (" + frame + " → " + child + (child == lidar_frame_ ? "" : ", /tf_static → " + lidar_frame_) +
            ", z up converted to z down)";
    return SensorTrajectory(Trajectory(std::move(body), chosen), T_child_lidar);
  }

  /// T_parent_child of /tf_static edges from `from` down to `to` (identity when equal).
  Eigen::Isometry3d static_path(const std::string& from, const std::string& to, const std::string& what) const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    std::string at = to;
    for (std::size_t hops = 0; at != from; ++hops) {
      const auto it = bag_.static_parent.find(at);
      if (it == bag_.static_parent.end() || hops > bag_.static_parent.size()) {
        throw InputError(located(dir(), "/tf_static", "expected a chain of static transforms from " + what + " to the lidar frame '" + to +
                                                          "', found none; the static frames are " + frames(bag_.static_parent)));
      }
      T = it->second.second * T;
      at = it->second.first;
    }
    return T;
  }

  SensorTrajectory from_tf(const std::string& fixed_frame, std::string* used) const {
    // The lidar's ancestors: static edges up to one dynamic frame, then the dynamic edge's parent.
    std::string at = lidar_frame_;
    Eigen::Isometry3d T_body_lidar = Eigen::Isometry3d::Identity();
    while (bag_.static_parent.count(at) && !bag_.dynamic.count(at)) {
      const auto& [parent, T] = bag_.static_parent.at(at);
      T_body_lidar = T * T_body_lidar;
      at = parent;
    }
    const auto dyn = bag_.dynamic.find(at);
    if (dyn == bag_.dynamic.end()) {
      throw InputError(located(dir(), "/tf", "expected the lidar frame '" + lidar_frame_ + "' (the PointCloud2's frame_id) in the tf tree below a moving frame, found " +
                                                 (at == lidar_frame_ ? "no transform to it" : "'" + at + "' without a /tf parent") + "; /tf holds " +
                                                 frames(bag_.dynamic) + ", /tf_static " + frames(bag_.static_parent)));
    }
    const std::string& parent = dyn->second.parent;
    if (!fixed_frame.empty() && fixed_frame != parent) {
      throw InputError(located(dir(), "--bag-frame " + fixed_frame, "expected the parent of '" + at + "' in /tf, found '" + parent + "'"));
    }
    *used = "/tf " + parent + " → " + at + (at == lidar_frame_ ? "" : " and /tf_static → " + lidar_frame_) + " of " + dir() + " (z up converted to z down)";
    return SensorTrajectory(Trajectory(dyn->second.poses, "/tf"), T_body_lidar);
  }

  template <typename Map>
  static std::string frames(const Map& m) {
    std::string out;
    for (const auto& e : m) out += (out.empty() ? "" : ", ") + e.first;
    return out.empty() ? "none" : out;
  }

  ros2::PointCloud2 decode(const BagMessage& m) const {
    std::lock_guard<std::mutex> lock(read_);
    const std::vector<std::uint8_t> bytes = detail::read_message(bag_, m);
    try {
      return ros2::decode_point_cloud2(bytes.data(), bytes.size());
    } catch (const InputError& e) {
      throw InputError(located(dir(), record(cloud_topic_, m), e.what()));
    }
  }

  static bool has_timing(const ros2::PointCloud2& c) {
    for (const ros2::PointField& f : c.fields) {
      if (f.name == "time" || f.name == "t" || f.name == "timestamp" || f.name == "ring") return true;
    }
    return false;
  }

  VelodyneScan to_scan(const ros2::PointCloud2& c, Timestamp stamp, const BagMessage& m) const {
    const auto fail = [&](const std::string& why) { throw InputError(located(dir(), record(cloud_topic_, m), why)); };
    const std::uint64_t points = static_cast<std::uint64_t>(c.width) * c.height;
    if (points > kMaxScanPoints) fail("expected at most " + std::to_string(kMaxScanPoints) + " points, found " + std::to_string(points));
    if (static_cast<std::uint64_t>(c.point_step) * c.width > c.row_step) {
      fail("expected row_step ≥ point_step × width = " + std::to_string(static_cast<std::uint64_t>(c.point_step) * c.width) + ", found " + std::to_string(c.row_step));
    }
    if (c.data.size() < static_cast<std::uint64_t>(c.row_step) * c.height) {
      fail("expected data of row_step × height = " + std::to_string(static_cast<std::uint64_t>(c.row_step) * c.height) + " bytes, found " +
           std::to_string(c.data.size()));
    }
    const ros2::PointField* field[6] = {};  // x y z intensity time ring
    const char* names[6] = {"x", "y", "z", "intensity", "time", "ring"};
    for (const ros2::PointField& f : c.fields) {
      for (int k = 0; k < 6; ++k) {
        const bool is = f.name == names[k] || (k == 4 && (f.name == "t" || f.name == "timestamp"));
        if (!is) continue;
        if (ros2::point_field_size(f.datatype) == 0 || f.count == 0 ||
            f.offset + ros2::point_field_size(f.datatype) > c.point_step) {
          fail("expected field " + f.name + " of a known datatype within point_step " + std::to_string(c.point_step) + ", found datatype " +
               std::to_string(f.datatype) + " at offset " + std::to_string(f.offset));
        }
        field[k] = &f;
      }
    }
    if (!field[0] || !field[1] || !field[2]) fail("expected the fields x, y and z, found " + std::to_string(c.fields.size()) + " fields without them");
    VelodyneScan scan;
    scan.stamp_us = stamp;
    const bool absolute = field[4] && field[4]->name == "timestamp";
    const bool integer_time = field[4] && field[4]->datatype != ros2::kFloat32 && field[4]->datatype != ros2::kFloat64;
    for (std::uint32_t row = 0; row < c.height; ++row) {
      for (std::uint32_t col = 0; col < c.width; ++col) {
        const std::uint8_t* p = c.data.data() + static_cast<std::size_t>(row) * c.row_step + static_cast<std::size_t>(col) * c.point_step;
        const auto value = [&](int k) { return field_value(p + field[k]->offset, field[k]->datatype, c.is_bigendian); };
        const double x = value(0), y = value(1), z = value(2);
        if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) continue;  // no return (organised clouds)
        scan.points_sensor.emplace_back(static_cast<float>(x), static_cast<float>(-y), static_cast<float>(-z));
        scan.intensity.push_back(field[3] ? static_cast<float>(value(3)) : 0.0f);
        if (field[5]) scan.ring.push_back(static_cast<std::uint8_t>(value(5)));
        if (field[4]) {
          const double t = value(4);  // float: seconds; integer: nanoseconds; "timestamp": absolute
          const double us = integer_time ? t / 1e3 : t * 1e6;
          scan.point_stamps_us.push_back(absolute ? std::llround(us) : stamp + std::llround(us));
        }
      }
    }
    return scan;
  }

  BagIndex bag_;
  std::string cloud_topic_, lidar_frame_, poses_used_, odometry_used_;
  std::vector<Timestamp> stamps_;
  std::vector<const BagMessage*> scans_;
  SensorTrajectory poses_, odometry_;
  bool compensated_ = true;
  mutable std::mutex read_;
};

bool is_mcap(const std::string& path) {
  if (!fs::is_regular_file(path)) return false;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  unsigned char magic[5] = {};
  const bool ok = std::fread(magic, 1, 5, f) == 5 && std::memcmp(magic, "\x89MCAP", 5) == 0;
  std::fclose(f);
  return ok;
}

std::unique_ptr<Source> open_mcap(const std::string& path, const SourceOptions& options) {
  if (!fs::is_regular_file(path)) throw InputError(located(path, "", "expected an MCAP bag (a file), found none"));
  if (!options.poses_tum.empty()) throw InputError(located(options.poses_tum, "", "a TUM pose file is for kitti and pcd sources; " + path + " is a bag"));
  return std::make_unique<McapSource>(path, options);
}

}  // namespace

SourceFormat mcap_source_format() {
  return {"mcap", "mcap (a ROS 2 bag: PointCloud2 + Odometry or tf)", "an MCAP bag (*.mcap)", is_mcap, open_mcap};
}

}  // namespace steadymap
