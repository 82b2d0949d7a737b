#pragma once
// The exact merge of NDT-OM maps of one world frame, voxel size and tiling, cell by cell, with the
// builder's own update rules (what `steadymap merge` runs on each submap):
//  - statistics: N, mean and scatter merged exactly (formats' merge_statistics, the fusion of a
//    scan's points into a cell); points per class summed;
//  - occupancy: log-odds added and clamped to ±occupancy.clamp as the builder clamps after every
//    update (clamp_log_odds), after each map in input order;
//  - fusing a free cell (N = 0, what the other map's rays crossed; in archives with
//    export_free_cells) is a free-space update: a cell whose log-odds is then ≤ 0 loses its
//    statistics (drops_statistics), as in the builder. Fusing a cell with points is a hit, after
//    which the builder drops nothing: a cell of points at log-odds ≤ 0 (hits after carving, which
//    builders write too) keeps its statistics.
// Order: with all log-odds > 0 (every exported cell of a default build) clamping after each map is
// the clamp of the sum, so the result does not depend on the input order (up to float rounding of
// the mean and scatter, ~1e-7 relative). What a joint build of the same traversals does
// differently (one traversal's rays carving the other's cells) is in docs/CONVENTIONS.md §3.
#include <vector>

#include "steadymap/formats/io/archive.h"
#include "steadymap/ndt_om/ndt_om_builder.h"

namespace steadymap {

/// Fuses `other` into `cell` (both cells of one key) by the rules above; config supplies the
/// occupancy clamp and drop_statistics_when_free.
void fuse_cell(NdtCell* cell, const NdtCell& other, const NdtOmConfig& config);

/// The merged submap of `tile` from the submaps of that tile of several maps (`parts`, in input
/// order; each sorted by key and holding only cells of the tile). Cells are sorted by key; a cell
/// left without points is kept only when config.export_free_cells.
Submap merge_submaps(const TileKey& tile, const std::vector<Submap>& parts, const NdtOmConfig& config);

}  // namespace steadymap
