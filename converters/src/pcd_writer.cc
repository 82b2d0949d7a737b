// The only translation unit that includes PCL: binary PCD through pcl::io.
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include "steadymap/converters/point_cloud.h"
#include "steadymap/formats/atomic_file.h"
#include "steadymap/formats/error.h"

namespace steadymap {

void write_pcd(const std::string& path, const PointCloud& cloud) {
  if (cloud.intensity.size() != cloud.size()) throw InputError(located(path, "", "expected one intensity per point"));
  pcl::PointCloud<pcl::PointXYZI> out;
  out.resize(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    pcl::PointXYZI& p = out[i];
    p.x = cloud.points[i].x();
    p.y = cloud.points[i].y();
    p.z = cloud.points[i].z();
    p.intensity = cloud.intensity[i];
  }
  out.width = static_cast<std::uint32_t>(cloud.size());
  out.height = 1;
  out.is_dense = true;
  write_atomically(path, [&](const std::string& tmp) {
    if (cloud.size() == 0) throw InputError(located(path, "", "expected at least one point to write"));
    if (pcl::io::savePCDFileBinary(tmp, out) != 0)
      throw InputError(located(path, "", "PCL could not write the PCD file"));
  });
}

}  // namespace steadymap
