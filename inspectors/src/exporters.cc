// Format names, the dispatcher and the point-sink choice by extension.
#include <algorithm>

#include "steadymap/formats/util/atomic_file.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/inspectors/exporters.h"

namespace steadymap {
namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  std::string tail = s.substr(s.size() - suffix.size());
  std::transform(tail.begin(), tail.end(), tail.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return tail == suffix;
}

}  // namespace

std::unique_ptr<PointSink> make_point_sink(const std::string& path, const std::vector<PointField>& fields) {
  if (ends_with(path, ".ply")) return make_ply_sink(path, fields, {"steadymap"});
  if (ends_with(path, ".pcd")) return make_pcd_sink(path, fields);
  throw InputError(located(path, "", "expected a .ply or .pcd file name for the point output"));
}

ExportStats export_pcd(const std::string& map_path, const std::string& out_path, CellSelection selection, MapFrame frame) {
  const ArchiveReader reader(map_path);
  auto sink = make_pcd_sink(out_path, cell_point_fields());
  return export_cell_points(reader, selection, sink.get(), frame);
}

ExportFormat parse_export_format(const std::string& text) {
  if (text == "pcd") return ExportFormat::kPcd;
  if (text == "ply") return ExportFormat::kPly;
  if (text == "bt" || text == "octomap") return ExportFormat::kOctomap;
  if (text == "ot") return ExportFormat::kOctomapFull;
  if (text == "beluga") return ExportFormat::kBeluga;
  if (text == "ellipsoids") return ExportFormat::kEllipsoids;
  throw InputError(located("--format", "", "expected pcd, ply, bt, ot, beluga or ellipsoids, found " + quote_input(text)));
}

std::string to_string(ExportFormat format) {
  switch (format) {
    case ExportFormat::kPcd: return "pcd";
    case ExportFormat::kPly: return "ply";
    case ExportFormat::kOctomap: return "bt";
    case ExportFormat::kOctomapFull: return "ot";
    case ExportFormat::kBeluga: return "beluga";
    case ExportFormat::kEllipsoids: return "ellipsoids";
  }
  return "?";
}

namespace {
// --format and the file name must agree: a PCD file under a .ply name is refused.
void require_extension(const std::string& out_path, ExportFormat format) {
  if (is_special_file(out_path)) return;  // a device or a FIFO (`-o /dev/null`) has no name to agree with
  const char* extension = format == ExportFormat::kPcd                                     ? ".pcd"
                          : format == ExportFormat::kPly || format == ExportFormat::kEllipsoids ? ".ply"
                          : format == ExportFormat::kOctomap                                 ? ".bt"
                          : format == ExportFormat::kOctomapFull                             ? ".ot"
                                                                                             : ".h5";
  if (!ends_with(out_path, extension)) {
    throw InputError(located(out_path, "", std::string("--format ") + to_string(format) + " writes a " + extension +
                                               " file: name the output *" + extension + " (or pick the format of its extension)"));
  }
}
}  // namespace

ExportStats export_map(const std::string& map_path, const std::string& out_path, ExportFormat format,
                       CellSelection selection, MapFrame frame, double sigma) {
  require_extension(out_path, format);
  switch (format) {
    case ExportFormat::kPcd: return export_pcd(map_path, out_path, selection, frame);
    case ExportFormat::kPly: return export_ply(map_path, out_path, selection, frame);
    case ExportFormat::kOctomap: return export_octomap(map_path, out_path, frame);
    case ExportFormat::kOctomapFull: return export_octomap_full(map_path, out_path, frame);
    case ExportFormat::kBeluga: return export_beluga(map_path, out_path, frame);
    case ExportFormat::kEllipsoids: return export_ellipsoids(map_path, out_path, sigma, frame);
  }
  throw std::logic_error("export_map: unknown format");
}

}  // namespace steadymap
