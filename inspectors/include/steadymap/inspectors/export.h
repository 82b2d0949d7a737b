#pragma once
// `steadymap export`: a map in the formats of the ecosystem, streamed submap by submap.
//  - Point clouds of the cell means (world frame) with class, N and occupancy fields: PLY and PCD,
//    written by the converters' point sinks (converters/point_sink.h).
//  - beluga's NDT HDF5 layout (here): flat datasets `resolution`, `cells`, `means`, `covariances`.
//  - OctoMap `.bt` and `.ot` (exporters.h, through the octomap library).
//  - NDT ellipsoids as a PLY triangle mesh (here).
// This header and the PLY / beluga writers need no OctoMap; exporters.h does.
#include <cstdint>
#include <string>
#include <vector>

#include "steadymap/converters/point_sink.h"
#include "steadymap/formats/io/archive.h"
#include "steadymap/formats/core/frame.h"

namespace steadymap {

/// Which cells become points.
enum class CellSelection {
  kWithPoints,  ///< Cells with n > 0 (the default: free-space cells have no mean).
  kOccupied,    ///< Cells with log-odds > 0.
  kAll,         ///< Every cell; cells without points sit at their centre.
};
/// "points", "occupied", "all"; throws InputError naming the bad value.
CellSelection parse_cell_selection(const std::string& text);

/// The fields of an exported cell: x y z (mean, world frame [m], float32), red green blue (colour
/// of the dominant class, render_palette.h), dynamic_class (0 S, 1 E, 2 D, 255 none), n, log_odds,
/// occupancy (probability 1/(1+exp(−log_odds))), s_points e_points d_points.
std::vector<PointField> cell_point_fields();

struct ExportStats {
  std::uint64_t cells_read = 0;       ///< Cells in the archive.
  std::uint64_t written = 0;          ///< Points / cells / voxels written.
  std::uint64_t occupied = 0;         ///< Of those written, occupied (log-odds > 0).
  std::uint64_t free = 0;             ///< Of those written, free (log-odds < 0).
  std::uint64_t skipped = 0;          ///< Cells read but not written (selection, no Gaussian, unknown).
};
std::string export_stats_to_text(const ExportStats& stats, const std::string& format, const std::string& path);

/// Streams the selected cells of `reader` into `sink` (fields: cell_point_fields()) and finishes it.
/// frame: the archive's FRD or REP-103 FLU (formats/core/frame.h: keys, means and covariances mapped).
ExportStats export_cell_points(const ArchiveReader& reader, CellSelection selection, PointSink* sink,
                               MapFrame frame = MapFrame::kFrd);

/// PLY of the cell means (see cell_point_fields()).
ExportStats export_ply(const std::string& map_path, const std::string& out_path,
                       CellSelection selection = CellSelection::kWithPoints, MapFrame frame = MapFrame::kFrd);

/// beluga's 3-D NDT map (`beluga::io::load_from_hdf5`, beluga_tools NDTMap3D.from_hdf5): datasets
/// `resolution` (float64 scalar, the voxel size), `cells` (int32 N×3, our cell keys = floor(p / v),
/// beluga's convention), `means` (float64 N×3, world frame [m]), `covariances` (float64 N×3×3,
/// regularised as SCHEMA.md says). Only cells that are occupied (log-odds > 0) and have a Gaussian
/// are written: beluga's map has no other kind of cell. Root attributes record the source map, its
/// frame and georeference (beluga ignores them).
/// With frame flu the cells, means and covariances are REP-103 (z up; formats/core/frame.h).
ExportStats export_beluga(const std::string& map_path, const std::string& out_path, MapFrame frame = MapFrame::kFrd);

/// NDT ellipsoids for mesh viewers: a binary PLY mesh with one icosahedron (12 vertices, 20
/// triangles, outward) per occupied cell with a Gaussian, scaled to `sigma` standard deviations
/// along the covariance's principal axes (regularised as SCHEMA.md says) around the mean [m, world
/// frame `frame`]. Vertices of cell k are 12k … 12k + 11, cells in archive order.
ExportStats export_ellipsoids(const std::string& map_path, const std::string& out_path, double sigma = 2.0,
                              MapFrame frame = MapFrame::kFrd);

}  // namespace steadymap
