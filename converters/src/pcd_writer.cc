// The only translation unit that includes PCL: PCD through PCL's header writer, the binary body
// streamed by PointSink (point_sink.h). PCL's savePCDFileBinary loses the cause of a failed write
// (errno is overwritten before it throws), so only the header comes from PCL.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include "steadymap/converters/point_sink.h"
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

}  // namespace steadymap
