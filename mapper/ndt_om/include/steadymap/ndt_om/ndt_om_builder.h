#pragma once
// The NDT-OM map builder (Saarinen et al. 2013, fusion per Stoyanov et al. 2013; CONVENTIONS §3).
// Per scan, in the world frame:
//  1. points are binned into the scan's own cells (PointBatch per cell);
//  2. free space: every ray is walked voxel by voxel (exact Amanatides–Woo traversal) from the
//     sensor origin to stop_before_hit_cells voxels before its end; each crossed cell gets the
//     Gaussian-aware update of free_space.h, once per ray. The updates of one scan are summed per
//     cell (in fixed point, so the sum is exact and independent of thread count) and applied once,
//     against the map as it was before the scan; then the log-odds is clamped;
//  3. hits: each scan cell's batch is fused into the map cell by the exact merge
//     (merge_statistics) and adds n · hit_log_odds; clamp.
// Points are never invented: a cell's statistics hold exactly the points that fell in it (and are
// dropped, by default, when its log-odds falls to ≤ 0). Cells are kept per submap (Tiling: a cell
// belongs to the tile holding its centre), so finished submaps can be taken out to bound memory.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "steadymap/formats/core/map_metadata.h"
#include "steadymap/formats/core/cell_key.h"
#include "steadymap/formats/core/dynamic_class.h"
#include "steadymap/formats/core/ndt_cell.h"

namespace steadymap {

/// The map's parameters (voxel size, tiling, δm, occupancy and Gaussian constants: what the archive
/// keeps, formats/core/map_metadata.h) and how the builder gets there.
struct NdtOmConfig : MapParameters {
  /// Rays ending on points outside δm (a parked car in a static map) still carve the space before
  /// them: it was observed empty. False: only rays of fused points carve.
  bool carve_with_all_rays = true;
  /// One ray per distinct end cell, aimed at the mean of its points and counted once per point,
  /// instead of one ray per point (rays to one 0.6 m cell cross nearly the same cells). ~3× faster.
  bool bundle_rays = true;
  /// Keep the log-odds of cells that rays crossed but no point hit (the dense NDT-OM model: a cell
  /// seen empty before a car parks there starts negative). False: rays only update cells with points.
  bool track_free_cells = true;
  /// A cell whose log-odds falls to ≤ 0 loses its statistics (the reference drops its Gaussian);
  /// its log-odds stays. False: the statistics stay, unused while log-odds ≤ 0.
  bool drop_statistics_when_free = true;
  bool export_free_cells = false;  ///< Also export cells without points (N = 0) into submaps.
  int num_threads = 1;             ///< Threads for ray traversal; the map does not depend on it.

  /// Empty when valid, else a message naming the first bad field.
  std::string validate() const;
};

/// The builder's clamping of an updated log-odds to [−occupancy.clamp, +occupancy.clamp] (after
/// every scan's free-space and hit updates; `steadymap merge` after every fused map).
float clamp_log_odds(double log_odds, const OccupancyParams& occupancy);
/// Whether a cell with this (updated) log-odds loses its statistics: drop_statistics_when_free and
/// log-odds ≤ 0 (the reference drops the Gaussian of a cell that became free).
bool drops_statistics(float log_odds, const NdtOmConfig& config);

/// One scan ready for the map; every position in the world frame.
struct MapScan {
  Eigen::Vector3d origin_world = Eigen::Vector3d::Zero();  ///< Sensor origin at the scan time [m, world].
  std::vector<Eigen::Vector3d> points_world;               ///< Ray end points [m, world].
  /// Class per point (same size as points_world), or empty when unknown: then every point is
  /// fused (δm must be all classes) and counted in N only, not in NdtCell::class_points.
  std::vector<DynamicClass> classes;
};

struct BuilderCounters {
  std::uint64_t scans = 0;
  std::uint64_t points = 0;               ///< Points offered.
  std::uint64_t points_fused = 0;         ///< Points in δm within range, fused into cells.
  std::uint64_t points_out_of_range = 0;  ///< Farther than occupancy.max_ray_length (or at the origin): ignored.
  std::uint64_t rays = 0;                 ///< Rays traced (bundles when bundle_rays).
  std::uint64_t voxels_traversed = 0;     ///< Voxel visits of all rays.
  std::uint64_t free_cell_updates = 0;    ///< Distinct cells updated as free, summed over scans.
};

/// The state of one cell.
struct CellState {
  float log_odds = 0.0f;
  std::optional<NdtCell> stats;  ///< Absent for a cell without points; its log_odds field is set.
};

class NdtOmBuilder {
 public:
  /// Throws InputError when config.validate() fails.
  explicit NdtOmBuilder(const NdtOmConfig& config);
  ~NdtOmBuilder();
  NdtOmBuilder(NdtOmBuilder&&) noexcept;
  NdtOmBuilder& operator=(NdtOmBuilder&&) noexcept;

  /// Adds one scan. Throws InputError if a point lies more than ±629 km (2^20 voxels) from the origin.
  void insert(const MapScan& scan);

  const NdtOmConfig& config() const;
  const BuilderCounters& counters() const;
  /// A cell's state, or nullopt for a cell the map never touched (or whose submap was taken).
  std::optional<CellState> cell(const CellKey& key) const;
  /// Submaps in memory, sorted.
  std::vector<TileKey> tiles() const;
  std::size_t cells_in_memory() const;
  std::size_t memory_bytes() const;

  /// Removes a submap from memory and returns its cells, sorted by key: cells with points, plus
  /// cells without when export_free_cells. Empty submap if the tile is not in memory.
  Submap take_submap(const TileKey& tile);
  /// Every cell of a submap including free ones (for checkpoints), without removing it.
  Submap snapshot_submap(const TileKey& tile) const;
  /// Replaces the map's content with submaps from snapshot_submap (checkpoint resume).
  void restore(const std::vector<Submap>& submaps, const BuilderCounters& counters);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace steadymap
