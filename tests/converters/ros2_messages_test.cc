// The CDR of the three ROS 2 messages against bytes written by hand from the message definitions
// (sensor_msgs/msg/PointCloud2, nav_msgs/msg/Odometry, tf2_msgs/msg/TFMessage): each field at its
// aligned offset (counted from the end of the 4-byte encapsulation header), little and big endian.
#include "steadymap/converters/ros2_messages.h"

#include <cstring>

#include "converters_test_util.h"

namespace steadymap {
namespace {

using Bytes = std::vector<std::uint8_t>;

// PointCloud2, little endian: stamp 1 s + 0.5 s, frame "velo", 1 × 2 points of one float32 field
// x at offset 0, point_step 4, row_step 8, data 1.0f, −2.5f, dense. Offsets are the body's.
const Bytes kCloudLe = {
    0x00, 0x01, 0x00, 0x00,                          // encapsulation: CDR little endian
    0x01, 0x00, 0x00, 0x00, 0x00, 0x65, 0xCD, 0x1D,  // 0: stamp.sec 1, stamp.nanosec 500000000
    0x05, 0x00, 0x00, 0x00, 'v', 'e', 'l', 'o', 0,  // 8: frame_id "velo" (5 with its NUL)
    0, 0, 0,                                         // 17: pad to 20
    0x01, 0x00, 0x00, 0x00,                          // 20: height 1
    0x02, 0x00, 0x00, 0x00,                          // 24: width 2
    0x01, 0x00, 0x00, 0x00,                          // 28: one field
    0x02, 0x00, 0x00, 0x00, 'x', 0,                 // 32: name "x"
    0, 0,                                            // 38: pad to 40
    0x00, 0x00, 0x00, 0x00,                          // 40: offset 0
    0x07,                                            // 44: datatype FLOAT32
    0, 0, 0,                                         // 45: pad to 48
    0x01, 0x00, 0x00, 0x00,                          // 48: count 1
    0x00,                                            // 52: is_bigendian false
    0, 0, 0,                                         // 53: pad to 56
    0x04, 0x00, 0x00, 0x00,                          // 56: point_step 4
    0x08, 0x00, 0x00, 0x00,                          // 60: row_step 8
    0x08, 0x00, 0x00, 0x00,                          // 64: 8 data bytes
    0x00, 0x00, 0x80, 0x3F, 0x00, 0x00, 0x20, 0xC0,  // 68: 1.0f, −2.5f
    0x01};                                           // 76: is_dense true

// TFMessage, big endian: one transform map → base at 2 s, translation (1, 0, −0.5), identity rotation.
Bytes tf_big_endian() {
  Bytes b = {0x00, 0x00, 0x00, 0x00,                  // encapsulation: CDR big endian
             0x00, 0x00, 0x00, 0x01,                  // 0: one transform
             0x00, 0x00, 0x00, 0x02, 0, 0, 0, 0,      // 4: stamp 2 s, 0 ns
             0x00, 0x00, 0x00, 0x04, 'm', 'a', 'p', 0,  // 12: frame_id "map"
             0x00, 0x00, 0x00, 0x05, 'b', 'a', 's', 'e', 0,  // 20: child_frame_id "base"
             0, 0, 0};                                // 29: pad to 32
  const auto f64 = [&](std::initializer_list<std::uint8_t> v) { b.insert(b.end(), v); };
  f64({0x3F, 0xF0, 0, 0, 0, 0, 0, 0});     // 32: x 1.0
  f64({0, 0, 0, 0, 0, 0, 0, 0});           // 40: y 0
  f64({0xBF, 0xE0, 0, 0, 0, 0, 0, 0});     // 48: z −0.5
  for (int i = 0; i < 3; ++i) f64({0, 0, 0, 0, 0, 0, 0, 0});  // 56: rotation x y z 0
  f64({0x3F, 0xF0, 0, 0, 0, 0, 0, 0});     // 80: rotation w 1
  return b;
}

TEST(Ros2Messages, PointCloud2FromHandWrittenBytes) {
  const ros2::PointCloud2 m = ros2::decode_point_cloud2(kCloudLe.data(), kCloudLe.size());
  EXPECT_EQ(m.header.stamp.sec, 1);
  EXPECT_EQ(m.header.stamp.nanosec, 500000000u);
  EXPECT_EQ(ros2::to_microseconds(m.header.stamp), 1500000);
  EXPECT_EQ(m.header.frame_id, "velo");
  EXPECT_EQ(m.height, 1u);
  EXPECT_EQ(m.width, 2u);
  ASSERT_EQ(m.fields.size(), 1u);
  EXPECT_EQ(m.fields[0].name, "x");
  EXPECT_EQ(m.fields[0].offset, 0u);
  EXPECT_EQ(m.fields[0].datatype, ros2::kFloat32);
  EXPECT_EQ(m.fields[0].count, 1u);
  EXPECT_FALSE(m.is_bigendian);
  EXPECT_EQ(m.point_step, 4u);
  EXPECT_EQ(m.row_step, 8u);
  ASSERT_EQ(m.data.size(), 8u);
  float x[2];
  std::memcpy(x, m.data.data(), 8);
  EXPECT_EQ(x[0], 1.0f);
  EXPECT_EQ(x[1], -2.5f);
  EXPECT_TRUE(m.is_dense);
  EXPECT_EQ(ros2::encode(m), kCloudLe);  // the encoder writes the same bytes
}

TEST(Ros2Messages, TfMessageBigEndianFromHandWrittenBytes) {
  const Bytes b = tf_big_endian();
  ASSERT_EQ(b.size(), 92u);
  const ros2::TFMessage m = ros2::decode_tf_message(b.data(), b.size());
  ASSERT_EQ(m.transforms.size(), 1u);
  const ros2::TransformStamped& t = m.transforms[0];
  EXPECT_EQ(t.header.stamp.sec, 2);
  EXPECT_EQ(t.header.frame_id, "map");
  EXPECT_EQ(t.child_frame_id, "base");
  EXPECT_EQ(t.translation, Eigen::Vector3d(1.0, 0.0, -0.5));
  EXPECT_EQ(t.rotation.coeffs(), Eigen::Vector4d(0, 0, 0, 1));  // x y z w
  // Encoded little endian and read back: the same message.
  const Bytes le = ros2::encode(m);
  EXPECT_EQ(le[1], 0x01);
  const ros2::TFMessage back = ros2::decode_tf_message(le.data(), le.size());
  EXPECT_EQ(back.transforms[0].translation, t.translation);
  EXPECT_EQ(back.transforms[0].child_frame_id, "base");
}

// Odometry, little endian: stamp 3 s, "odom" → "base_link", position (1, 2, 3), orientation
// (x y z w) (0, 0, 0.6, 0.8), pose covariance [0] = 0.25, twist linear x = 5, the rest 0.
TEST(Ros2Messages, OdometryFromHandWrittenBytes) {
  Bytes b = {0x00, 0x01, 0x00, 0x00,
             0x03, 0, 0, 0, 0, 0, 0, 0,                       // 0: stamp 3 s
             0x05, 0, 0, 0, 'o', 'd', 'o', 'm', 0,           // 8: frame_id "odom"
             0, 0, 0,                                         // 17: pad to 20
             0x0A, 0, 0, 0, 'b', 'a', 's', 'e', '_', 'l', 'i', 'n', 'k', 0,  // 20: child "base_link"
             0, 0};                                           // 34: pad to 36 … then to 40 for float64
  b.insert(b.end(), {0, 0, 0, 0});                            // 36: pad to 40
  const auto f64 = [&](double v) {
    std::uint8_t raw[8];
    std::memcpy(raw, &v, 8);  // IEEE 754 little endian on this host
    b.insert(b.end(), raw, raw + 8);
  };
  for (double v : {1.0, 2.0, 3.0, 0.0, 0.0, 0.6, 0.8}) f64(v);  // 40: position, orientation
  f64(0.25);                                                     // 96: covariance[0]
  for (int i = 1; i < 36; ++i) f64(0.0);
  for (double v : {5.0, 0.0, 0.0, 0.0, 0.0, 0.0}) f64(v);        // 384: twist linear, angular
  for (int i = 0; i < 36; ++i) f64(0.0);                         // 432: twist covariance
  ASSERT_EQ(b.size(), 4u + 720u);
  const ros2::Odometry m = ros2::decode_odometry(b.data(), b.size());
  EXPECT_EQ(m.header.frame_id, "odom");
  EXPECT_EQ(m.child_frame_id, "base_link");
  EXPECT_EQ(m.pose.position, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(m.pose.orientation.coeffs(), Eigen::Vector4d(0, 0, 0.6, 0.8));
  EXPECT_EQ(m.pose_covariance[0], 0.25);
  EXPECT_EQ(m.linear.x(), 5.0);
  EXPECT_EQ(ros2::encode(m), b);
}

TEST(Ros2Messages, ShortOrForeignBytesAreRefusedNamingTheField) {
  Bytes cut(kCloudLe.begin(), kCloudLe.begin() + 70);  // the data runs past the end
  EXPECT_INPUT_ERROR(ros2::decode_point_cloud2(cut.data(), cut.size()), "sensor_msgs/msg/PointCloud2", "expected data", "ends at byte 70");
  Bytes huge = kCloudLe;
  huge[4 + 28] = 0xFF;  // 255 fields in 45 bytes
  EXPECT_INPUT_ERROR(ros2::decode_point_cloud2(huge.data(), huge.size()), "fields of at most");
  Bytes foreign = kCloudLe;
  foreign[1] = 0x07;  // not a CDR encapsulation
  EXPECT_INPUT_ERROR(ros2::decode_point_cloud2(foreign.data(), foreign.size()), "CDR encapsulation header");
  EXPECT_INPUT_ERROR(ros2::decode_odometry(kCloudLe.data(), 3), "nav_msgs/msg/Odometry", "4-byte CDR encapsulation header");
}

TEST(Ros2Messages, TimeInMicroseconds) {
  EXPECT_EQ(ros2::from_microseconds(1547131046710002).sec, 1547131046);
  EXPECT_EQ(ros2::from_microseconds(1547131046710002).nanosec, 710002000u);
  EXPECT_EQ(ros2::to_microseconds(ros2::from_microseconds(-1)), -1);
  EXPECT_EQ(ros2::from_microseconds(-1).sec, -1);
  EXPECT_EQ(ros2::from_microseconds(-1).nanosec, 999999000u);
}

}  // namespace
}  // namespace steadymap
