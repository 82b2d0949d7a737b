#pragma once
// The exports that need OctoMap (target steadymap_exporters), kept out of steadymap_inspectors, and
// the PCD export and point-sink choice beside them (PCD through converters/point_sink.h). No PCL or
// OctoMap type appears in this header.
#include <memory>
#include <string>
#include <vector>

#include "steadymap/inspectors/export.h"

namespace steadymap {

/// PLY or PCD chosen by the extension of `path` (.ply / .pcd); InputError for anything else.
std::unique_ptr<PointSink> make_point_sink(const std::string& path, const std::vector<PointField>& fields);

/// PCD of the cell means (fields: cell_point_fields(), colour packed as `rgb`).
ExportStats export_pcd(const std::string& map_path, const std::string& out_path,
                       CellSelection selection = CellSelection::kWithPoints, MapFrame frame = MapFrame::kFrd);

/// OctoMap binary tree (.bt, octomap::OcTree::writeBinary) at the map's voxel size. Both occupied
/// (log-odds > 0) and free (log-odds < 0) cells are written, so viewers show carved free space;
/// cells with log-odds exactly 0 are unknown and skipped. Voxel boundaries coincide (OctoMap keys
/// are floor(p / resolution) + 32768), so each cell is exactly one OctoMap voxel; cells beyond
/// OctoMap's ±32768-voxel range are an InputError. `.bt` keeps only the binary state: the log-odds
/// magnitude, the Gaussians and the frame are lost. The octree is the one thing held in memory
/// (a few bytes per voxel after pruning each submap), never more than one submap of cells.
ExportStats export_octomap(const std::string& map_path, const std::string& out_path, MapFrame frame = MapFrame::kFrd);
/// OctoMap full tree (.ot, octomap::OcTree::write) of the same voxels keeping each cell's log-odds
/// (OctoMap's clamping thresholds set to ±occupancy.clamp of the archive, so no value is clipped;
/// stored as float like the archive). Cells with log-odds exactly 0 are unknown and skipped.
ExportStats export_octomap_full(const std::string& map_path, const std::string& out_path, MapFrame frame = MapFrame::kFrd);

enum class ExportFormat { kPcd, kPly, kOctomap, kOctomapFull, kBeluga, kEllipsoids };
/// "pcd", "ply", "bt" (or "octomap"), "ot", "beluga", "ellipsoids"; throws InputError naming the bad value.
ExportFormat parse_export_format(const std::string& text);
std::string to_string(ExportFormat format);

/// Dispatches to the writers above; `selection` applies to pcd / ply only, `sigma` to ellipsoids,
/// `frame` to all (frame.h).
ExportStats export_map(const std::string& map_path, const std::string& out_path, ExportFormat format,
                       CellSelection selection = CellSelection::kWithPoints, MapFrame frame = MapFrame::kFrd,
                       double sigma = 2.0);

}  // namespace steadymap
