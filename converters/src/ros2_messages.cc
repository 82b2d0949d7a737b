#include "steadymap/converters/ros2_messages.h"

#include <cstring>
#include <utility>

#include "steadymap/formats/core/error.h"

namespace steadymap::ros2 {
namespace {

bool host_little() {
  const std::uint16_t one = 1;
  std::uint8_t first;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

/// Reads CDR after its encapsulation header, in the byte order the header gives.
class CdrReader {
 public:
  CdrReader(const std::uint8_t* bytes, std::size_t size, const char* type) : bytes_(bytes), size_(size), type_(type) {
    if (size < 4) fail("the 4-byte CDR encapsulation header", std::to_string(size) + " bytes");
    if (bytes[0] != 0 || (bytes[1] != 0 && bytes[1] != 1)) {
      fail("a CDR encapsulation header 00 00 (big endian) or 00 01 (little endian)", "bytes " + std::to_string(bytes[0]) + " " + std::to_string(bytes[1]));
    }
    little_ = bytes[1] == 1;
    at_ = 4;
  }

  template <typename T>
  T number(const char* field) {
    align(sizeof(T));
    need(sizeof(T), field);
    std::uint8_t raw[sizeof(T)];
    std::memcpy(raw, bytes_ + at_, sizeof(T));
    if (little_ != host_little()) {
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(raw[i], raw[sizeof(T) - 1 - i]);
    }
    T v;
    std::memcpy(&v, raw, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  bool boolean(const char* field) { return number<std::uint8_t>(field) != 0; }
  std::string text(const char* field) {
    const std::uint32_t n = number<std::uint32_t>(field);
    need(n, field);
    if (n == 0) return "";  // some writers leave out the NUL of an empty string
    if (bytes_[at_ + n - 1] != 0) fail(std::string(field) + " ending in a NUL byte", "none");
    std::string s(reinterpret_cast<const char*>(bytes_ + at_), n - 1);
    at_ += n;
    return s;
  }
  /// A sequence count, each element at least `min_bytes` long (so a count cannot run past the end).
  std::uint32_t count(const char* field, std::size_t min_bytes) {
    const std::uint32_t n = number<std::uint32_t>(field);
    if (min_bytes > 0 && static_cast<std::uint64_t>(n) * min_bytes > size_ - at_) {
      fail(std::string(field) + " of at most " + std::to_string((size_ - at_) / min_bytes) + " elements (the bytes left)", std::to_string(n));
    }
    return n;
  }
  void bytes(std::size_t n, std::vector<std::uint8_t>* out, const char* field) {
    need(n, field);
    out->assign(bytes_ + at_, bytes_ + at_ + n);
    at_ += n;
  }
  Time time(const char* field) { return {number<std::int32_t>(field), number<std::uint32_t>(field)}; }
  Header header() { return {time("header.stamp"), text("header.frame_id")}; }
  Eigen::Vector3d vector3(const char* field) {
    const double x = number<double>(field), y = number<double>(field), z = number<double>(field);
    return {x, y, z};
  }
  Eigen::Quaterniond quaternion(const char* field) {
    const double x = number<double>(field), y = number<double>(field), z = number<double>(field), w = number<double>(field);
    return Eigen::Quaterniond(w, x, y, z);
  }
  template <std::size_t N>
  void doubles(std::array<double, N>* out, const char* field) {
    for (double& v : *out) v = number<double>(field);
  }

 private:
  void align(std::size_t n) {
    const std::size_t body = at_ - 4;
    at_ += (n - body % n) % n;
  }
  void need(std::size_t n, const char* field) {
    if (at_ > size_ || n > size_ - at_) {
      fail(std::string(field) + " (" + std::to_string(n) + " bytes at byte " + std::to_string(at_) + ")",
           "the message ends at byte " + std::to_string(size_));
    }
  }
  [[noreturn]] void fail(const std::string& expected, const std::string& found) const {
    throw InputError(std::string(type_) + ": expected " + expected + ", found " + found);
  }

  const std::uint8_t* bytes_;
  std::size_t size_;
  const char* type_;
  bool little_ = true;
  std::size_t at_ = 0;
};

/// Writes little-endian CDR.
class CdrWriter {
 public:
  CdrWriter() : out_{0, 1, 0, 0} {}
  template <typename T>
  void number(T v) {
    align(sizeof(T));
    std::uint8_t raw[sizeof(T)];
    std::memcpy(raw, &v, sizeof(T));
    if (!host_little()) {
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(raw[i], raw[sizeof(T) - 1 - i]);
    }
    out_.insert(out_.end(), raw, raw + sizeof(T));
  }
  void boolean(bool b) { number<std::uint8_t>(b ? 1 : 0); }
  void text(const std::string& s) {
    number<std::uint32_t>(static_cast<std::uint32_t>(s.size() + 1));
    out_.insert(out_.end(), s.begin(), s.end());
    out_.push_back(0);
  }
  void bytes(const std::vector<std::uint8_t>& b) {
    number<std::uint32_t>(static_cast<std::uint32_t>(b.size()));
    out_.insert(out_.end(), b.begin(), b.end());
  }
  void time(const Time& t) {
    number(t.sec);
    number(t.nanosec);
  }
  void header(const Header& h) {
    time(h.stamp);
    text(h.frame_id);
  }
  void vector3(const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) number(v[i]);
  }
  void quaternion(const Eigen::Quaterniond& q) {
    number(q.x()), number(q.y()), number(q.z()), number(q.w());
  }
  template <std::size_t N>
  void doubles(const std::array<double, N>& v) {
    for (double d : v) number(d);
  }
  std::vector<std::uint8_t> take() { return std::move(out_); }

 private:
  void align(std::size_t n) {
    const std::size_t body = out_.size() - 4;
    out_.resize(out_.size() + (n - body % n) % n, 0);
  }
  std::vector<std::uint8_t> out_;
};

}  // namespace

std::size_t point_field_size(std::uint8_t datatype) {
  switch (datatype) {
    case kInt8: case kUint8: return 1;
    case kInt16: case kUint16: return 2;
    case kInt32: case kUint32: case kFloat32: return 4;
    case kFloat64: return 8;
    default: return 0;
  }
}

PointCloud2 decode_point_cloud2(const std::uint8_t* bytes, std::size_t size) {
  CdrReader r(bytes, size, "sensor_msgs/msg/PointCloud2");
  PointCloud2 m;
  m.header = r.header();
  m.height = r.number<std::uint32_t>("height");
  m.width = r.number<std::uint32_t>("width");
  const std::uint32_t fields = r.count("fields", 13);  // name (≥ 4 bytes), offset, datatype, count
  for (std::uint32_t i = 0; i < fields; ++i) {
    PointField f;
    f.name = r.text("fields[].name");
    f.offset = r.number<std::uint32_t>("fields[].offset");
    f.datatype = r.number<std::uint8_t>("fields[].datatype");
    f.count = r.number<std::uint32_t>("fields[].count");
    m.fields.push_back(std::move(f));
  }
  m.is_bigendian = r.boolean("is_bigendian");
  m.point_step = r.number<std::uint32_t>("point_step");
  m.row_step = r.number<std::uint32_t>("row_step");
  r.bytes(r.count("data", 1), &m.data, "data");
  m.is_dense = r.boolean("is_dense");
  return m;
}

Odometry decode_odometry(const std::uint8_t* bytes, std::size_t size) {
  CdrReader r(bytes, size, "nav_msgs/msg/Odometry");
  Odometry m;
  m.header = r.header();
  m.child_frame_id = r.text("child_frame_id");
  m.pose.position = r.vector3("pose.pose.position");
  m.pose.orientation = r.quaternion("pose.pose.orientation");
  r.doubles(&m.pose_covariance, "pose.covariance");
  m.linear = r.vector3("twist.twist.linear");
  m.angular = r.vector3("twist.twist.angular");
  r.doubles(&m.twist_covariance, "twist.covariance");
  return m;
}

TFMessage decode_tf_message(const std::uint8_t* bytes, std::size_t size) {
  CdrReader r(bytes, size, "tf2_msgs/msg/TFMessage");
  TFMessage m;
  const std::uint32_t n = r.count("transforms", 4 + 4 + 4 + 4 + 7 * 8);
  for (std::uint32_t i = 0; i < n; ++i) {
    TransformStamped t;
    t.header = r.header();
    t.child_frame_id = r.text("transforms[].child_frame_id");
    t.translation = r.vector3("transforms[].transform.translation");
    t.rotation = r.quaternion("transforms[].transform.rotation");
    m.transforms.push_back(std::move(t));
  }
  return m;
}

std::vector<std::uint8_t> encode(const PointCloud2& m) {
  CdrWriter w;
  w.header(m.header);
  w.number(m.height);
  w.number(m.width);
  w.number<std::uint32_t>(static_cast<std::uint32_t>(m.fields.size()));
  for (const PointField& f : m.fields) {
    w.text(f.name);
    w.number(f.offset);
    w.number(f.datatype);
    w.number(f.count);
  }
  w.boolean(m.is_bigendian);
  w.number(m.point_step);
  w.number(m.row_step);
  w.bytes(m.data);
  w.boolean(m.is_dense);
  return w.take();
}

std::vector<std::uint8_t> encode(const Odometry& m) {
  CdrWriter w;
  w.header(m.header);
  w.text(m.child_frame_id);
  w.vector3(m.pose.position);
  w.quaternion(m.pose.orientation);
  w.doubles(m.pose_covariance);
  w.vector3(m.linear);
  w.vector3(m.angular);
  w.doubles(m.twist_covariance);
  return w.take();
}

std::vector<std::uint8_t> encode(const TFMessage& m) {
  CdrWriter w;
  w.number<std::uint32_t>(static_cast<std::uint32_t>(m.transforms.size()));
  for (const TransformStamped& t : m.transforms) {
    w.header(t.header);
    w.text(t.child_frame_id);
    w.vector3(t.translation);
    w.quaternion(t.rotation);
  }
  return w.take();
}

std::int64_t to_microseconds(const Time& t) { return static_cast<std::int64_t>(t.sec) * 1000000 + t.nanosec / 1000; }

Time from_microseconds(std::int64_t us) {
  std::int64_t sec = us / 1000000, rest = us % 1000000;
  if (rest < 0) --sec, rest += 1000000;
  return {static_cast<std::int32_t>(sec), static_cast<std::uint32_t>(rest * 1000)};
}

#define STEADYMAP_ROS2_HEADER \
  "MSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n"
#define STEADYMAP_ROS2_TIME "MSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n"

const char* const kPointCloud2Definition =
    "std_msgs/Header header\nuint32 height\nuint32 width\nPointField[] fields\nbool is_bigendian\nuint32 point_step\n"
    "uint32 row_step\nuint8[] data\nbool is_dense\n"
    "================================================================================\n" STEADYMAP_ROS2_HEADER
    "================================================================================\n" STEADYMAP_ROS2_TIME
    "================================================================================\n"
    "MSG: sensor_msgs/PointField\nuint8 INT8=1\nuint8 UINT8=2\nuint8 INT16=3\nuint8 UINT16=4\nuint8 INT32=5\nuint8 UINT32=6\n"
    "uint8 FLOAT32=7\nuint8 FLOAT64=8\nstring name\nuint32 offset\nuint8 datatype\nuint32 count\n";

const char* const kOdometryDefinition =
    "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/PoseWithCovariance pose\ngeometry_msgs/TwistWithCovariance twist\n"
    "================================================================================\n" STEADYMAP_ROS2_HEADER
    "================================================================================\n" STEADYMAP_ROS2_TIME
    "================================================================================\n"
    "MSG: geometry_msgs/PoseWithCovariance\nPose pose\nfloat64[36] covariance\n"
    "================================================================================\n"
    "MSG: geometry_msgs/Pose\nPoint position\nQuaternion orientation\n"
    "================================================================================\n"
    "MSG: geometry_msgs/Point\nfloat64 x\nfloat64 y\nfloat64 z\n"
    "================================================================================\n"
    "MSG: geometry_msgs/Quaternion\nfloat64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n"
    "================================================================================\n"
    "MSG: geometry_msgs/TwistWithCovariance\nTwist twist\nfloat64[36] covariance\n"
    "================================================================================\n"
    "MSG: geometry_msgs/Twist\nVector3 linear\nVector3 angular\n"
    "================================================================================\n"
    "MSG: geometry_msgs/Vector3\nfloat64 x\nfloat64 y\nfloat64 z\n";

const char* const kTFMessageDefinition =
    "geometry_msgs/TransformStamped[] transforms\n"
    "================================================================================\n"
    "MSG: geometry_msgs/TransformStamped\nstd_msgs/Header header\nstring child_frame_id\nTransform transform\n"
    "================================================================================\n" STEADYMAP_ROS2_HEADER
    "================================================================================\n" STEADYMAP_ROS2_TIME
    "================================================================================\n"
    "MSG: geometry_msgs/Transform\nVector3 translation\nQuaternion rotation\n"
    "================================================================================\n"
    "MSG: geometry_msgs/Vector3\nfloat64 x\nfloat64 y\nfloat64 z\n"
    "================================================================================\n"
    "MSG: geometry_msgs/Quaternion\nfloat64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n";

#undef STEADYMAP_ROS2_HEADER
#undef STEADYMAP_ROS2_TIME

}  // namespace steadymap::ros2
