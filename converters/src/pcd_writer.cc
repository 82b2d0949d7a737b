// The only translation unit that includes PCL: binary PCD with PCL's own header.
// PCL's savePCDFileBinary loses the cause of a failed write (errno is overwritten before it throws),
// so the header comes from PCL and the points go through a checked stream that names the cause.
#include <cerrno>
#include <cstring>
#include <fstream>
#include <limits>
#include <vector>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include "steadymap/converters/point_cloud.h"
#include "steadymap/formats/atomic_file.h"
#include "steadymap/formats/error.h"

namespace steadymap {

void write_pcd(const std::string& path, const PointCloud& cloud) {
  if (cloud.intensity.size() != cloud.size()) throw InputError(located(path, "", "expected one intensity per point"));
  if (cloud.size() == 0) throw InputError(located(path, "", "expected at least one point to write"));
  if (cloud.size() >= static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw InputError(located(path, "", "expected fewer than 2^31 points for a PCD file"));
  }
  const pcl::PointCloud<pcl::PointXYZI> fields_only;  // the header takes its fields and default viewpoint
  const std::string header =
      pcl::PCDWriter::generateHeader<pcl::PointXYZI>(fields_only, static_cast<int>(cloud.size())) + "DATA binary\n";
  // Binary PCD rows are the fields without padding: x y z intensity, 4 float32 each.
  std::vector<float> rows(4 * cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    rows[4 * i + 0] = static_cast<float>(cloud.points[i].x());
    rows[4 * i + 1] = static_cast<float>(cloud.points[i].y());
    rows[4 * i + 2] = static_cast<float>(cloud.points[i].z());
    rows[4 * i + 3] = cloud.intensity[i];
  }
  write_text_atomically(path, [&](std::ostream& out) {
    out << header;
    out.write(reinterpret_cast<const char*>(rows.data()), static_cast<std::streamsize>(rows.size() * sizeof(float)));
  });
}

}  // namespace steadymap
