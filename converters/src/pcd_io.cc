// The only translation unit that includes PCL: PCD through PCL's header writer, the binary body
// streamed by PointSink (point_sink.h); and the pcd source's scans read and written with PCL's
// PCDReader / PCDWriter (source.h). PCL's savePCDFileBinary loses the cause of a failed write
// (errno is overwritten before it throws), so only the header comes from PCL.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <filesystem>

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include "steadymap/converters/point_sink.h"
#include "steadymap/converters/source.h"
#include "steadymap/formats/error.h"

namespace steadymap {
namespace {

std::uint8_t pcl_datatype(PointFieldType t) {
  switch (t) {
    case PointFieldType::kFloat32: return pcl::PCLPointField::FLOAT32;
    case PointFieldType::kUint8: return pcl::PCLPointField::UINT8;
    case PointFieldType::kUint32: return pcl::PCLPointField::UINT32;
  }
  return 0;
}

bool starts_rgb(const std::vector<PointField>& f, std::size_t i) {
  auto is = [&](std::size_t j, const char* name) {
    return j < f.size() && f[j].name == name && f[j].type == PointFieldType::kUint8;
  };
  return is(i, "red") && is(i + 1, "green") && is(i + 2, "blue");
}

class PcdSink final : public PointSink {
 public:
  PcdSink(const std::string& path, const std::vector<PointField>& fields) : PointSink(path, fields) {
    std::uint32_t offset = 0;
    for (std::size_t i = 0; i < fields.size(); ++i) {
      pcl::PCLPointField f;
      f.offset = offset;
      f.count = 1;
      if (starts_rgb(fields, i)) {
        f.name = "rgb";
        f.datatype = pcl::PCLPointField::FLOAT32;
        rgb_at_.push_back(i);
        i += 2;
      } else {
        f.name = fields[i].name;
        f.datatype = pcl_datatype(fields[i].type);
      }
      offset += pcl::getFieldSize(f.datatype);
      layout_.fields.push_back(f);
    }
    layout_.point_step = offset;
    layout_.height = 1;
  }

 protected:
  std::string header(std::uint64_t count) const override {
    if (count > std::numeric_limits<std::uint32_t>::max()) {
      throw InputError(located(destination(), "", "PCD holds at most 2^32 - 1 points, found " + std::to_string(count)));
    }
    pcl::PCLPointCloud2 cloud = layout_;
    cloud.width = static_cast<std::uint32_t>(count);
    cloud.row_step = cloud.point_step * cloud.width;
    std::string h = pcl::PCDWriter().generateHeaderBinary(cloud, Eigen::Vector4f::Zero(), Eigen::Quaternionf::Identity());
    if (h.find("\nDATA ") == std::string::npos) h += "DATA binary\n";
    return h;
  }

  void encode(const double* values, std::string* row) const override {
    std::size_t next_rgb = 0;
    for (std::size_t i = 0; i < fields().size(); ++i) {
      if (next_rgb < rgb_at_.size() && rgb_at_[next_rgb] == i) {
        const auto channel = [&](std::size_t j) {
          return static_cast<std::uint32_t>(std::clamp(std::lround(values[j]), 0L, 255L));
        };
        const std::uint32_t packed = channel(i) << 16 | channel(i + 1) << 8 | channel(i + 2);
        char bytes[4];
        std::memcpy(bytes, &packed, 4);
        row->append(bytes, 4);
        ++next_rgb;
        i += 2;
        continue;
      }
      encode_one(fields()[i].type, values[i], row);
    }
  }

 private:
  pcl::PCLPointCloud2 layout_;
  std::vector<std::size_t> rgb_at_;  ///< Indices (in fields()) of each "red" that starts an rgb triple.
};

}  // namespace

std::unique_ptr<PointSink> make_pcd_sink(const std::string& path, const std::vector<PointField>& fields) {
  return std::make_unique<PcdSink>(path, fields);
}

// ---- The pcd source's scans (source.h) ----

namespace {

const pcl::PCLPointField* field(const pcl::PCLPointCloud2& c, const char* name) {
  for (const pcl::PCLPointField& f : c.fields) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

/// The value of field f of point i as double, whatever its PCL type.
double value(const pcl::PCLPointCloud2& c, const pcl::PCLPointField& f, std::size_t i) {
  const std::uint8_t* p = c.data.data() + i * c.point_step + f.offset;
  auto get = [p](auto v) {
    std::memcpy(&v, p, sizeof v);
    return static_cast<double>(v);
  };
  switch (f.datatype) {
    case pcl::PCLPointField::INT8: return get(std::int8_t{});
    case pcl::PCLPointField::UINT8: return get(std::uint8_t{});
    case pcl::PCLPointField::INT16: return get(std::int16_t{});
    case pcl::PCLPointField::UINT16: return get(std::uint16_t{});
    case pcl::PCLPointField::INT32: return get(std::int32_t{});
    case pcl::PCLPointField::UINT32: return get(std::uint32_t{});
    case pcl::PCLPointField::FLOAT32: return get(float{});
    case pcl::PCLPointField::FLOAT64: return get(double{});
    default: return std::numeric_limits<double>::quiet_NaN();
  }
}

pcl::PCLPointCloud2 read_header(const std::string& path, Eigen::Vector4f* origin, Eigen::Quaternionf* orientation) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(located(path, "", "expected a PCD file, found none"));
  pcl::PCLPointCloud2 cloud;
  int version = 0, type = 0;
  unsigned int offset = 0;
  if (pcl::PCDReader().readHeader(path, cloud, *origin, *orientation, version, type, offset) != 0) {
    throw InputError(located(path, "header", "expected a PCD header PCL can read, found none"));
  }
  return cloud;
}

Eigen::Isometry3d viewpoint(const Eigen::Vector4f& origin, const Eigen::Quaternionf& q) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q.cast<double>().normalized().toRotationMatrix();
  T.translation() = origin.head<3>().cast<double>();
  return T;
}

}  // namespace

Eigen::Isometry3d read_pcd_viewpoint(const std::string& path) {
  Eigen::Vector4f origin;
  Eigen::Quaternionf q;
  read_header(path, &origin, &q);
  return viewpoint(origin, q);
}

bool pcd_has_label_field(const std::string& path) {
  Eigen::Vector4f origin;
  Eigen::Quaternionf q;
  return field(read_header(path, &origin, &q), "label") != nullptr;
}

PcdScan read_pcd_scan(const std::string& path) {
  Eigen::Vector4f origin;
  Eigen::Quaternionf q;
  read_header(path, &origin, &q);  // a missing or bad file named before PCL prints to stderr
  pcl::PCLPointCloud2 c;
  if (pcl::io::loadPCDFile(path, c, origin, q) != 0) throw InputError(located(path, "", "expected a PCD file PCL can read, found a corrupt one"));
  const pcl::PCLPointField *x = field(c, "x"), *y = field(c, "y"), *z = field(c, "z");
  if (!x || !y || !z) throw InputError(located(path, "FIELDS", "expected the fields x, y and z, found " + std::string(x ? "" : "no x ") + (y ? "" : "no y ") + (z ? "" : "no z")));
  const pcl::PCLPointField *in = field(c, "intensity"), *label = field(c, "label");
  const std::size_t n = static_cast<std::size_t>(c.width) * c.height;
  if (n > kMaxScanPoints) throw InputError(located(path, "POINTS", "expected at most " + std::to_string(kMaxScanPoints) + " points, found " + std::to_string(n)));
  PcdScan s;
  s.viewpoint = viewpoint(origin, q);
  s.points.resize(n);
  if (in) s.intensity.resize(n);
  if (label) s.labels.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double px = value(c, *x, i), py = value(c, *y, i), pz = value(c, *z, i);
    if (!std::isfinite(px) || !std::isfinite(py) || !std::isfinite(pz)) {
      throw InputError(located(path, "point " + std::to_string(i), "expected finite x, y, z, found (" + std::to_string(px) + ", " +
                                                                        std::to_string(py) + ", " + std::to_string(pz) + ")"));
    }
    s.points[i] = Eigen::Vector3f(static_cast<float>(px), static_cast<float>(py), static_cast<float>(pz));
    if (in) s.intensity[i] = static_cast<float>(value(c, *in, i));
    if (label) s.labels[i] = static_cast<std::uint32_t>(value(c, *label, i));
  }
  return s;
}

void write_pcd_scan(const std::string& path, const PcdScan& scan, const std::string& encoding) {
  pcl::PCLPointCloud2 c;
  std::uint32_t offset = 0;
  auto add = [&](const char* name, std::uint8_t type) {
    pcl::PCLPointField f;
    f.name = name;
    f.offset = offset;
    f.datatype = type;
    f.count = 1;
    offset += pcl::getFieldSize(type);
    c.fields.push_back(f);
  };
  add("x", pcl::PCLPointField::FLOAT32);
  add("y", pcl::PCLPointField::FLOAT32);
  add("z", pcl::PCLPointField::FLOAT32);
  const bool with_intensity = !scan.intensity.empty(), with_label = !scan.labels.empty();
  if (with_intensity) add("intensity", pcl::PCLPointField::FLOAT32);
  if (with_label) add("label", pcl::PCLPointField::UINT32);
  c.point_step = offset;
  c.width = static_cast<std::uint32_t>(scan.points.size());
  c.height = 1;
  c.row_step = c.point_step * c.width;
  c.is_dense = true;
  c.data.resize(static_cast<std::size_t>(c.row_step));
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    std::uint8_t* p = c.data.data() + i * c.point_step;
    std::memcpy(p, scan.points[i].data(), 12);
    if (with_intensity) std::memcpy(p + 12, &scan.intensity[i], 4);
    if (with_label) std::memcpy(p + (with_intensity ? 16 : 12), &scan.labels[i], 4);
  }
  Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  origin.head<3>() = scan.viewpoint.translation().cast<float>();
  const Eigen::Quaternionf q(Eigen::Quaterniond(scan.viewpoint.linear()).cast<float>());
  pcl::PCDWriter w;
  int rc = 0;
  if (encoding == "ascii") rc = w.writeASCII(path, c, origin, q, 9);
  else if (encoding == "binary") rc = w.writeBinary(path, c, origin, q);
  else if (encoding == "binary_compressed") rc = w.writeBinaryCompressed(path, c, origin, q);
  else throw InputError("PCD encoding: expected ascii, binary or binary_compressed, found " + quote_input(encoding));
  if (rc != 0) throw InputError(located(path, "", "could not write the PCD file"));
}

}  // namespace steadymap
