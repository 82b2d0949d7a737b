// The registry of input formats: one line per format, in the order detection tries them. A format
// is one reader file that defines its SourceFormat (name, help, detection, reader) and one line here.
#include "steadymap/converters/source.h"

namespace steadymap {

SourceFormat robotcar_source_format();  // source_robotcar.cc
SourceFormat kitti_source_format();     // source_kitti.cc
SourceFormat pcd_source_format();       // source_pcd.cc
SourceFormat mcap_source_format();      // source_mcap.cc

const std::vector<SourceFormat>& source_formats() {
  static const std::vector<SourceFormat> formats = {robotcar_source_format(), kitti_source_format(), pcd_source_format(), mcap_source_format()};
  return formats;
}

}  // namespace steadymap
