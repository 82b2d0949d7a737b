// ROS 2 bags (MCAP): a sequence written by write_bag and read back through the mcap source gives
// the same scans and poses; its odometry read from nav_msgs/Odometry and from /tf + /tf_static
// agrees to 1e-9; broken bags are refused naming the file and the record.
#include "steadymap/converters/bag_writer.h"

#include <cmath>
#include <fstream>
#include <map>
#include <tuple>

#include <mcap/writer.hpp>

#include "converters_test_util.h"
#include "steadymap/converters/ros2_messages.h"
#include "steadymap/converters/source.h"

namespace steadymap {
namespace {

namespace fs = std::filesystem;

/// Three scans 0.1 s apart with rings and point stamps; the body drives a curve, the sensor is
/// mounted 1 m ahead, 1.5 m up, turned by π in yaw (like the RobotCar left Velodyne).
class FakeSource final : public Source {
 public:
  explicit FakeSource(bool odometry) : Source("fake"), odometry_(odometry) {
    std::vector<StampedPose> body;
    for (int k = 0; k <= 12; ++k) {
      const double t = 0.05 * k;
      body.push_back({900000 + 50000 * k, se3_from_xyzrpy(5.0 * t, 0.4 * t * t, 0.02 * t, 0.01, -0.02, 0.3 * t)});
    }
    trajectory_ = SensorTrajectory(Trajectory(std::move(body), "fake"), se3_from_xyzrpy(1.0, 0.0, -1.5, 0.0, 0.05, 3.1));
  }
  std::string format() const override { return "fake"; }
  const std::vector<Timestamp>& stamps() const override { return stamps_; }
  VelodyneScan read_scan(Timestamp stamp) const override {
    VelodyneScan s;
    s.stamp_us = stamp;
    for (int i = 0; i < 5; ++i) {
      s.points_sensor.emplace_back(1.5f * i + 0.125f, -2.0f + 0.5f * i, 1.75f - 0.25f * i);
      s.intensity.push_back(10.0f * i);
      s.ring.push_back(static_cast<std::uint8_t>(3 * i));
      s.point_stamps_us.push_back(stamp + 10000 * i);
    }
    return s;
  }
  std::string scan_path(Timestamp) const override { return "fake"; }
  std::string sensor_frame() const override { return "velodyne_left"; }
  std::string labels_path(Timestamp) const override { return "fake"; }
  bool has_labels(Timestamp) const override { return false; }
  std::vector<std::uint32_t> read_scan_labels(Timestamp, std::size_t) const override { return {}; }
  std::string label_file_name(Timestamp) const override { return "fake.label"; }
  bool has_poses() const override { return true; }
  SourcePoses ground_truth(const PoseOptions&) const override {
    SourcePoses p;
    p.trajectory = trajectory_;
    return p;
  }
  bool has_odometry() const override { return odometry_; }
  SourcePoses odometry(const PoseOptions& o) const override { return ground_truth(o); }

  SensorTrajectory trajectory_;

 private:
  bool odometry_;
  std::vector<Timestamp> stamps_ = {1000000, 1100000, 1200000};
};

std::string write_fake_bag(const std::string& name, const std::string& compression, bool odometry = true) {
  const std::string path = (test::scratch_dir("converters_bag_" + name) / "fake.mcap").string();
  BagWriteOptions options;
  options.compression = compression;
  const BagWriteSummary s = write_bag(FakeSource(odometry), path, options);
  EXPECT_EQ(s.scans, 3u);
  return path;
}

SourceOptions bag(const std::string& poses_topic, const std::string& odometry_topic = "") {
  SourceOptions o;
  o.format = "mcap";
  o.poses_topic = poses_topic;
  o.odometry_topic = odometry_topic;
  return o;
}

TEST(Bag, WrittenAndReadBackGivesTheSameScansAndPoses) {
  const FakeSource fake(true);
  for (const char* compression : {"zstd", "lz4", "none"}) {
    const std::string path = write_fake_bag(std::string("round_trip_") + compression, compression);
    EXPECT_EQ(detect_source_format(path), "mcap");
    const std::unique_ptr<Source> s = open_source(path, bag("/ground_truth", "/odom"));
    EXPECT_EQ(s->stamps(), fake.stamps()) << compression;
    EXPECT_EQ(s->sensor_frame(), "velodyne_left");
    EXPECT_FALSE(s->motion_compensated());  // rings and point times: deskewed like a RobotCar sweep
    for (Timestamp t : fake.stamps()) {
      const VelodyneScan a = fake.read_scan(t), b = s->read_scan(t);
      EXPECT_EQ(a.points_sensor, b.points_sensor) << compression;  // z up and back: exact
      EXPECT_EQ(a.intensity, b.intensity);
      EXPECT_EQ(a.ring, b.ring);
      EXPECT_EQ(a.point_stamps_us, b.point_stamps_us);
      const Eigen::Isometry3d expected = fake.trajectory_.T_world_sensor(t);
      EXPECT_TRUE(s->ground_truth({}).trajectory.T_world_sensor(t).isApprox(expected, 1e-12));
    }
    // The odometry's body and mount: the sensor interpolated between body poses as the source did.
    for (Timestamp t = 900000; t <= 1500000; t += 12345) {
      EXPECT_LT((s->odometry({}).trajectory.T_world_sensor(t).matrix() - fake.trajectory_.T_world_sensor(t).matrix()).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
}

TEST(Bag, OdometryFromNavMsgsAndFromTfAgreeTo1e9) {
  const std::string path = write_fake_bag("odometry_tf", "zstd");
  const std::unique_ptr<Source> odom = open_source(path, bag("/odom")), tf = open_source(path, bag("tf"));
  double worst = 0;
  for (Timestamp t = 900000; t <= 1500000; t += 1000) {
    const Eigen::Matrix4d d = odom->ground_truth({}).trajectory.T_world_sensor(t).matrix() - tf->ground_truth({}).trajectory.T_world_sensor(t).matrix();
    worst = std::max(worst, d.cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_NE(odom->ground_truth({}).description.find("nav_msgs/Odometry /odom"), std::string::npos);
  EXPECT_NE(tf->ground_truth({}).description.find("/tf odom → odom_body"), std::string::npos);
}

TEST(Bag, AmbiguousOrMissingChoicesListWhatTheBagHolds) {
  const std::string path = write_fake_bag("choices", "zstd");
  // two Odometry topics: the poses must be chosen
  EXPECT_INPUT_ERROR(open_source(path, bag("")), path, "--poses-topic", "expected one topic of nav_msgs/msg/Odometry", "found 2",
                     "/ground_truth (nav_msgs/msg/Odometry, 3 messages)", "/odom (nav_msgs/msg/Odometry, 13 messages)",
                     "/points (sensor_msgs/msg/PointCloud2, 3 messages)");
  SourceOptions o = bag("/odom");
  o.cloud_topic = "/velodyne_points";
  EXPECT_INPUT_ERROR(open_source(path, o), "--topic /velodyne_points", "found no such topic", "/points (sensor_msgs/msg/PointCloud2, 3 messages)");
  EXPECT_INPUT_ERROR(open_source(path, bag("/points")), "--poses-topic /points", "expected a topic of nav_msgs/msg/Odometry", "found sensor_msgs/msg/PointCloud2");
  // no /tf at all: the lidar frame is in no tf tree
  const std::string no_tf = write_fake_bag("no_tf", "zstd", false);
  EXPECT_INPUT_ERROR(open_source(no_tf, bag("tf")), no_tf, "/tf", "expected the lidar frame 'velodyne_left'", "/tf holds none");
}

std::vector<char> bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), {});
}
void write_bytes(const std::string& path, const std::vector<char>& b) { std::ofstream(path, std::ios::binary).write(b.data(), static_cast<std::streamsize>(b.size())); }

TEST(Bag, BrokenBagsAreRefusedNamingTheRecord) {
  const std::string good = write_fake_bag("broken", "none");
  const std::vector<char> b = bytes_of(good);
  const fs::path dir = fs::path(good).parent_path();
  // truncated
  const std::string cut = (dir / "cut.mcap").string();
  write_bytes(cut, std::vector<char>(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(b.size() / 2)));
  EXPECT_INPUT_ERROR(open_source(cut, bag("/odom")), "cut.mcap", "a truncated file");
  // a byte of a scan changed: its chunk's CRC no longer matches
  std::vector<char> flipped = b;
  const std::string marker = "velodyne_left";
  const auto at = std::search(flipped.begin() + static_cast<std::ptrdiff_t>(b.size() / 2), flipped.end(), marker.begin(), marker.end());
  ASSERT_NE(at, flipped.end());
  *at = 'V';
  const std::string crc = (dir / "crc.mcap").string();
  write_bytes(crc, flipped);
  EXPECT_INPUT_ERROR(open_source(crc, bag("/odom")), "crc.mcap", "chunk at byte", "expected the records' CRC-32");
  // an unknown chunk compression
  const std::string zstd = write_fake_bag("broken_zstd", "zstd");
  std::vector<char> z = bytes_of(zstd);
  const std::string name = "zstd";
  for (auto it = std::search(z.begin(), z.end(), name.begin(), name.end()); it != z.end(); it = std::search(it, z.end(), name.begin(), name.end())) {
    std::copy_n("zzzz", 4, it);
  }
  const std::string unknown = (dir / "unknown.mcap").string();
  write_bytes(unknown, z);
  EXPECT_INPUT_ERROR(open_source(unknown, bag("/odom")), "unknown.mcap", "chunk at byte", "expected the compression zstd, lz4 or none, found 'zzzz'");
}

/// A bag of one message per (topic, type, bytes), log times 1 s apart.
void write_raw_bag(const std::string& path, const std::vector<std::tuple<std::string, const char*, const char*, std::vector<std::uint8_t>>>& messages) {
  mcap::McapWriter writer;
  ASSERT_TRUE(writer.open(path, mcap::McapWriterOptions("ros2")).ok());
  std::map<std::string, mcap::ChannelId> channels;
  std::uint64_t t = 1000000000;
  for (const auto& [topic, type, definition, bytes] : messages) {
    if (!channels.count(topic)) {
      mcap::Schema schema(type, "ros2msg", definition);
      writer.addSchema(schema);
      mcap::Channel channel(topic, "cdr", schema.id);
      writer.addChannel(channel);
      channels[topic] = channel.id;
    }
    mcap::Message m;
    m.channelId = channels[topic];
    m.sequence = 0;
    m.logTime = m.publishTime = t += 1000000000;
    m.data = reinterpret_cast<const std::byte*>(bytes.data());
    m.dataSize = bytes.size();
    ASSERT_TRUE(writer.write(m).ok());
  }
  writer.close();
}

// A driver's layout: big-endian data, fields in another order at their own offsets (float64 x y z
// after a uint32 time in ns and an intensity byte), 2 × 2 points with padding and a no-return (NaN).
TEST(Bag, AnyFieldLayoutAndByteOrderAsTheMessageDeclares) {
  ros2::PointCloud2 c;
  c.header = {{5, 0}, "os_lidar"};
  c.height = 2;
  c.width = 2;
  c.fields = {{"t", 0, ros2::kUint32, 1}, {"intensity", 4, ros2::kUint8, 1}, {"z", 8, ros2::kFloat64, 1}, {"y", 16, ros2::kFloat64, 1},
              {"x", 24, ros2::kFloat64, 1}};
  c.is_bigendian = true;
  c.point_step = 40;  // 8 bytes of padding after x
  c.row_step = 88;    // 8 bytes of padding after each row
  c.data.assign(176, 0);
  const auto put = [&](std::size_t at, const void* v, std::size_t n) {
    const auto* b = static_cast<const std::uint8_t*>(v);
    for (std::size_t i = 0; i < n; ++i) c.data[at + i] = b[n - 1 - i];  // big endian
  };
  const double xyz[4][3] = {{1.5, 2.0, -0.25}, {-3.0, 0.5, 1.0}, {std::nan(""), 0, 0}, {10.0, -10.0, 2.5}};
  for (int k = 0; k < 4; ++k) {
    const std::size_t at = static_cast<std::size_t>(k / 2) * 88 + static_cast<std::size_t>(k % 2) * 40;
    const std::uint32_t t_ns = 1000000u * static_cast<std::uint32_t>(k);  // k ms after the stamp
    const std::uint8_t intensity = static_cast<std::uint8_t>(50 + k);
    put(at, &t_ns, 4);
    put(at + 4, &intensity, 1);
    put(at + 8, &xyz[k][2], 8);
    put(at + 16, &xyz[k][1], 8);
    put(at + 24, &xyz[k][0], 8);
  }
  ros2::TFMessage tf;
  for (int k = 0; k < 3; ++k) {
    ros2::TransformStamped ts;
    ts.header = {{4 + k, 0}, "odom"};
    ts.child_frame_id = "os_lidar";
    ts.translation = Eigen::Vector3d(k, 0, 0);
    tf.transforms.push_back(ts);
  }
  const std::string path = (test::scratch_dir("converters_bag_layout") / "layout.mcap").string();
  write_raw_bag(path, {{"/tf", "tf2_msgs/msg/TFMessage", ros2::kTFMessageDefinition, ros2::encode(tf)},
                       {"/os/points", "sensor_msgs/msg/PointCloud2", ros2::kPointCloud2Definition, ros2::encode(c)}});
  const std::unique_ptr<Source> s = open_source(path);
  ASSERT_EQ(s->stamps(), std::vector<Timestamp>{5000000});
  const VelodyneScan scan = s->read_scan(5000000);
  ASSERT_EQ(scan.size(), 3u);  // the no-return left out
  EXPECT_EQ(scan.points_sensor[0], Eigen::Vector3f(1.5f, -2.0f, 0.25f));  // z up → z down
  EXPECT_EQ(scan.points_sensor[1], Eigen::Vector3f(-3.0f, -0.5f, -1.0f));
  EXPECT_EQ(scan.points_sensor[2], Eigen::Vector3f(10.0f, 10.0f, -2.5f));
  EXPECT_EQ(scan.intensity, (std::vector<float>{50, 51, 53}));
  EXPECT_EQ(scan.point_stamps_us, (std::vector<Timestamp>{5000000, 5001000, 5003000}));
  EXPECT_FALSE(s->motion_compensated());
  // the lidar frame moves in /tf itself: its poses are the transforms, 1 m a second along x (ROS) = x
  EXPECT_NEAR(s->ground_truth({}).trajectory.T_world_sensor(5500000).translation().x(), 1.5, 1e-12);
}

TEST(Bag, APointCloudWithLessDataThanItsRowsIsRefused) {
  const std::string path = (test::scratch_dir("converters_bag_short_cloud") / "short.mcap").string();
  {
    mcap::McapWriter writer;
    ASSERT_TRUE(writer.open(path, mcap::McapWriterOptions("ros2")).ok());
    mcap::Schema schema("sensor_msgs/msg/PointCloud2", "ros2msg", ros2::kPointCloud2Definition);
    writer.addSchema(schema);
    mcap::Channel channel("/points", "cdr", schema.id);
    writer.addChannel(channel);
    ros2::PointCloud2 c;
    c.header = {{1, 0}, "velo"};
    c.fields = {{"x", 0, ros2::kFloat32, 1}, {"y", 4, ros2::kFloat32, 1}, {"z", 8, ros2::kFloat32, 1}};
    c.width = 10;
    c.point_step = 12;
    c.row_step = 120;
    c.data.resize(100);  // 120 declared
    const std::vector<std::uint8_t> bytes = ros2::encode(c);
    mcap::Message m;
    m.channelId = channel.id;
    m.sequence = 0;
    m.logTime = m.publishTime = 1000000000;
    m.data = reinterpret_cast<const std::byte*>(bytes.data());
    m.dataSize = bytes.size();
    ASSERT_TRUE(writer.write(m).ok());
    writer.close();
  }
  EXPECT_INPUT_ERROR(open_source(path, bag("tf")), "short.mcap", "topic /points, message 0", "expected data of row_step × height = 120 bytes, found 100");
}

}  // namespace
}  // namespace steadymap
