#pragma once
// A lazy, bounded view of an NDT-OM archive (or of a map in memory, NdtMap) for localisation. Only the submaps near the particles
// are read; their occupied cells (log-odds > 0) with a Gaussian (formats cell_gaussian with the
// archive's GaussianParams) are kept, precomputed, in one flat hash table, so lookups by world
// position cross submap borders seamlessly.
//
// Threading: prepare() changes what is resident and must not run concurrently with anything else;
// find() is safe from any number of threads between prepare() calls.
#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "steadymap/formats/io/archive.h"
#include "steadymap/formats/core/flat_table.h"
#include "steadymap/formats/core/ndt_map.h"
#include "steadymap/localizer/ndt_mcl_config.h"

namespace steadymap {

namespace internal {
class CellBricks;
}

/// A map cell ready for scoring.
struct MapGaussian {
  std::array<float, 3> mean{};  ///< Mean minus the cell centre [m, world axes] (as NdtCell::mean).
  std::array<float, 6> cov{};   ///< Regularised covariance, upper triangle xx xy xz yy yz zz [m²].
};

/// What one prepare() call did.
struct MapPrepareStats {
  std::size_t wanted = 0;      ///< Submaps of the archive within the load radius.
  std::size_t loaded = 0;      ///< Submaps read from the file by this call.
  std::size_t evicted = 0;     ///< Submaps dropped from memory by this call.
  bool truncated = false;      ///< More submaps were wanted than max_cached_submaps: the farthest were left out.
};

class NdtMapView {
 public:
  /// Opens the archive (InputError on a bad file). Reads the index only; no cells yet.
  explicit NdtMapView(const std::string& archive_path, const MapViewConfig& config = {});
  explicit NdtMapView(ArchiveReader reader, const MapViewConfig& config = {});
  /// A map already in memory (e.g. from MapBuilder::finish or read_map): no file is touched.
  /// The view shares the map; the map must not change while the view lives.
  explicit NdtMapView(std::shared_ptr<const NdtMap> map, const MapViewConfig& config = {});
  ~NdtMapView();
  NdtMapView(const NdtMapView&) = delete;
  NdtMapView& operator=(const NdtMapView&) = delete;

  const ArchiveMetadata& metadata() const;
  /// The map's submaps (tile key, extent, cell count), read at construction, sorted by key.
  const std::vector<SubmapInfo>& index() const;
  double voxel_size() const;
  const MapViewConfig& config() const;

  /// Makes resident the submaps whose xy extent lies within load_radius of the box (world frame,
  /// metres; e.g. the particles' bounding box), nearest first, at most max_cached_submaps; evicts
  /// the least recently wanted others. Throws InputError if a submap cannot be read.
  MapPrepareStats prepare(const Eigen::AlignedBox2d& xy_box_world);

  /// The Gaussian of the occupied cell with this key, or nullptr.
  const MapGaussian* find(const CellKey& key) const {
    return packable(key) ? table_.find(pack_key(key)) : nullptr;
  }
  /// The Gaussian of the occupied cell that holds p (world frame, metres), or nullptr.
  const MapGaussian* find(const Eigen::Vector3d& p_world) const { return find(cell_key_of(p_world, voxel_size_)); }

  /// The coarse level (MapViewConfig::coarse_factor³ cells merged exactly; same rules), or the
  /// map's own level when coarse_factor is 1.
  double coarse_voxel_size() const { return coarse_voxel_size_; }
  const MapGaussian* find_coarse(const CellKey& coarse_key) const {
    if (coarse_voxel_size_ == voxel_size_) return find(coarse_key);
    return packable(coarse_key) ? coarse_table_.find(pack_key(coarse_key)) : nullptr;
  }
  std::size_t resident_coarse_cells() const { return coarse_table_.size(); }
  /// The lookup table of a level (keys packed with pack_key), for tight loops.
  const FlatTable<MapGaussian>& table(bool coarse) const {
    return coarse && coarse_voxel_size_ != voxel_size_ ? coarse_table_ : table_;
  }
  /// The same cells of a level laid out for the scoring's lookups (localizer/src/cell_bricks.h).
  const internal::CellBricks& bricks(bool coarse) const;

  std::vector<TileKey> resident_tiles() const;  ///< Sorted.
  std::size_t resident_cells() const { return table_.size(); }  ///< Cells in the lookup table.
  std::size_t submap_reads() const;             ///< Submaps read from the file since construction.

 private:
  void rebuild_table();
  void rebuild_coarse_table();

  struct Impl;
  std::unique_ptr<Impl> impl_;
  double voxel_size_ = 0.0, coarse_voxel_size_ = 0.0;
  FlatTable<MapGaussian> table_, coarse_table_;
};

/// How a scan point is matched against the map (match_points).
struct PointMatchParams {
  double max_mahalanobis = 9.0;  ///< Gate on the squared Mahalanobis distance [1] (9: 3σ).
  /// Isotropic standard deviation added to every map Gaussian, Σ + tolerance²·I, so that an
  /// estimate a few centimetres off still matches the thin Gaussians of walls [m].
  double tolerance = 0.1;
  std::size_t max_points = 2000;  ///< Points tested, evenly subsampled (every ⌈N / max_points⌉-th; 0: all).
};

/// How many of a scan's points a map explains at a pose (match_points).
struct PointMatch {
  std::size_t points = 0;   ///< Finite points tested (after the subsampling).
  /// Of those, the points within the gate of flat map cells only (ground, roofs): they match at any
  /// xy offset, so they say nothing about the pose and are left out of the fraction.
  std::size_t flat = 0;
  std::size_t matched = 0;  ///< Of those, the points within the gate of a map cell that is not flat.
  /// matched / (points − flat): the share of the informative points that match; 0 without any.
  double fraction() const {
    const std::size_t informative = points - flat;
    return informative ? static_cast<double>(matched) / static_cast<double>(informative) : 0.0;
  }
};

/// The points (vehicle frame [m]) placed in the world by T_world_vehicle, matched against the map:
/// a point p is within the gate of a map cell when the cell holds it or is one of that cell's 6 face
/// neighbours and its Gaussian (μ, Σ) has (p − μ)ᵀ (Σ + tolerance²·I)⁻¹ (p − μ) < max_mahalanobis.
/// A cell is flat when the normal of its Gaussian (the axis of least variance) lies within ~25° of
/// the world's z axis, as the scan NDT's horizontal cells. Only resident cells are seen (prepare():
/// the submaps within load_radius of the particles), so a point beyond them does not match;
/// non-finite points are left out. Safe between prepare() calls, like find().
PointMatch match_points(const NdtMapView& map, const Eigen::Isometry3d& T_world_vehicle,
                        const std::vector<Eigen::Vector3f>& points_vehicle, const PointMatchParams& params = {});

}  // namespace steadymap
