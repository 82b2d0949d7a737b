// Cells as points: the rows of the PLY / PCD exports, one submap at a time.
#include <cmath>
#include <cstdio>

#include "steadymap/formats/core/error.h"
#include "steadymap/inspectors/export.h"
#include "steadymap/inspectors/render_palette.h"

namespace steadymap {
namespace {

bool selected(const NdtCell& c, CellSelection selection) {
  switch (selection) {
    case CellSelection::kWithPoints: return c.n > 0;
    case CellSelection::kOccupied: return c.log_odds > 0;
    case CellSelection::kAll: return true;
  }
  return false;
}

// Row layout of cell_point_fields().
void cell_row(const CellKey& key, const NdtCell& c, double voxel_size, double* row) {
  const Eigen::Vector3d p_world = c.mean_world(key, voxel_size);
  const int dominant = dominant_class(c.class_points);
  const Rgb color = class_color(dominant);
  const double values[] = {p_world.x(), p_world.y(), p_world.z(), double(color.r), double(color.g), double(color.b),
                           dominant < 0 ? 255.0 : double(dominant), double(c.n), double(c.log_odds),
                           1.0 / (1.0 + std::exp(-double(c.log_odds))), double(c.class_points[0]),
                           double(c.class_points[1]), double(c.class_points[2])};
  std::copy(std::begin(values), std::end(values), row);
}

}  // namespace

CellSelection parse_cell_selection(const std::string& text) {
  if (text == "points") return CellSelection::kWithPoints;
  if (text == "occupied") return CellSelection::kOccupied;
  if (text == "all") return CellSelection::kAll;
  throw InputError(located("--cells", "", "expected points, occupied or all, found " + quote_input(text)));
}

std::vector<PointField> cell_point_fields() {
  using T = PointFieldType;
  return {{"x", T::kFloat32},      {"y", T::kFloat32},         {"z", T::kFloat32},       {"red", T::kUint8},
          {"green", T::kUint8},    {"blue", T::kUint8},        {"dynamic_class", T::kUint8}, {"n", T::kUint32},
          {"log_odds", T::kFloat32}, {"occupancy", T::kFloat32}, {"s_points", T::kUint32}, {"e_points", T::kUint32},
          {"d_points", T::kUint32}};
}

ExportStats export_cell_points(const ArchiveReader& reader, CellSelection selection, PointSink* sink, MapFrame frame) {
  if (sink->fields().size() != cell_point_fields().size()) throw std::logic_error("export_cell_points: sink fields");
  ExportStats stats;
  const double voxel = reader.metadata().voxel_size;
  double row[13];
  for (const SubmapInfo& info : reader.index()) {
    const Submap submap = to_frame(frame, reader.load_submap(info.key));
    for (std::size_t i = 0; i < submap.cells.size(); ++i) {
      const NdtCell& c = submap.cells[i];
      ++stats.cells_read;
      if (!selected(c, selection)) {
        ++stats.skipped;
        continue;
      }
      cell_row(submap.keys[i], c, voxel, row);
      sink->add(row);
      ++stats.written;
      stats.occupied += c.log_odds > 0;
      stats.free += c.log_odds < 0;
    }
  }
  sink->finish();
  return stats;
}

ExportStats export_ply(const std::string& map_path, const std::string& out_path, CellSelection selection, MapFrame frame) {
  const ArchiveReader reader(map_path);
  const ArchiveMetadata& m = reader.metadata();
  const std::vector<std::string> comments = {
      "steadymap cell means of " + map_path + " (world frame, metres" + std::string(frame == MapFrame::kFlu ? ", flu: x forward, y left, z up" : "") + ")",
      "map classes " + m.map_classes.to_string() + ", voxel size " + std::to_string(m.voxel_size) + " m",
      "georeference UTM " + (m.georeference.utm_zone.empty() ? std::string("(none)") : m.georeference.utm_zone)};
  auto sink = make_ply_sink(out_path, cell_point_fields(), comments);
  return export_cell_points(reader, selection, sink.get(), frame);
}

std::string export_stats_to_text(const ExportStats& s, const std::string& format, const std::string& path) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%s: %llu written (%llu occupied, %llu free) of %llu cells read, %llu skipped -> %s\n",
                format.c_str(), static_cast<unsigned long long>(s.written), static_cast<unsigned long long>(s.occupied),
                static_cast<unsigned long long>(s.free), static_cast<unsigned long long>(s.cells_read),
                static_cast<unsigned long long>(s.skipped), path.c_str());
  return buf;
}

}  // namespace steadymap
