#pragma once
// What a map is, apart from any file: its parameters, where its world frame sits on Earth, the
// traversals that went into it, and its submaps of cells. The archive (io/archive.h) stores these;
// the map builder fills them and the localizer reads them.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "steadymap/formats/core/cell_key.h"
#include "steadymap/formats/core/dynamic_class.h"
#include "steadymap/formats/core/ndt_cell.h"
#include "steadymap/formats/core/pose.h"

namespace steadymap {

/// Log-odds occupancy constants used to build the map (CONVENTIONS §3); kept in the archive.
struct OccupancyParams {
  double hit_log_odds = 0.405465;          ///< Added per point that ends in a cell: log(0.6/0.4).
  double miss_log_odds_empty = -0.2;       ///< Added when a ray crosses a cell without a Gaussian.
  double max_ray_length = 200.0;           ///< Longer rays carve no free space [m].
  double clamp = 25.0;                     ///< |log-odds| is clamped to this.
  double free_lik_min = 0.3;               ///< Gaussian-aware update skipped below this likelihood.
  double free_lik_scale = 0.1;             ///< l' = free_lik_scale · lik + 0.5.
  double sensor_noise = 0.06;              ///< σ = sensor_noise + range / range_noise_divisor [m].
  double range_noise_divisor = 60.0;
  double stop_before_hit_cells = 2.0;      ///< Free-space traversal stops this many cells before the hit.
};

/// One traversal that went into the map.
struct SourceTraversal {
  std::string name;
  Timestamp first_stamp_us = 0;
  Timestamp last_stamp_us = 0;
  /// Which recording it is (converters/source_identity.h): equal for one recording under any folder
  /// name; 0 = unknown (archives before format 2.1).
  std::uint64_t content_digest = 0;
  friend bool operator==(const SourceTraversal& a, const SourceTraversal& b) {
    return a.name == b.name && a.first_stamp_us == b.first_stamp_us && a.last_stamp_us == b.last_stamp_us &&
           a.content_digest == b.content_digest;
  }
};

/// Where the world frame sits on Earth: the first INS pose of the reference traversal (paper eq. 3).
struct Georeference {
  std::string frame_definition =
      "world = frame of the first INS pose of the reference traversal (x forward, y right, z down)";
  std::string utm_zone;                              ///< e.g. "30U"; empty when unknown.
  Eigen::Vector3d origin_ned = Eigen::Vector3d::Zero();  ///< UTM northing, easting, down of the origin [m].
  Eigen::Vector3d origin_rpy = Eigen::Vector3d::Zero();  ///< Roll, pitch, yaw of the origin, body→NED [rad].
};

/// What makes a map the map it is: its lattice, the classes it holds and the constants its cells
/// were built with. The builder's config (NdtOmConfig) and an archive's metadata (ArchiveMetadata)
/// both are MapParameters, so the parameters are declared, defaulted and checked once.
struct MapParameters {
  double voxel_size = 0.6;                 ///< Cell edge [m] (paper: 0.6).
  Tiling tiling;                           ///< Submaps, 200 × 200 × 20 m by default [m, world].
  ClassSet map_classes = ClassSet::all();  ///< δm: dynamic classes whose points go into the map.
  OccupancyParams occupancy;               ///< Log-odds constants.
  GaussianParams gaussian;                 ///< When a cell's statistics make a Gaussian.

  MapParameters& map_parameters() { return *this; }
  const MapParameters& map_parameters() const { return *this; }
  /// Empty when valid, else a message naming the first bad field.
  std::string validate() const;
};

/// Everything the root of an archive says about the map: its parameters and where it came from.
struct ArchiveMetadata : MapParameters {
  std::string writer_version;                ///< Filled by the writer when empty.
  Georeference georeference;
  std::vector<SourceTraversal> sources;
  std::map<std::string, std::string> extra;  ///< Free-form provenance (e.g. "poses": "gt").
};

/// Index entry of one submap, readable without touching its cells.
struct SubmapInfo {
  TileKey key;
  Eigen::Vector3d bounds_min = Eigen::Vector3d::Zero();  ///< Inclusive [m, world].
  Eigen::Vector3d bounds_max = Eigen::Vector3d::Zero();  ///< Exclusive [m, world].
  std::uint64_t cell_count = 0;
  std::optional<std::uint64_t> digest;  ///< submap_digest of its cells (format 2; absent in format 1).
};

/// A submap's cells; keys[i] is the key of cells[i]; sorted by key when written.
struct Submap {
  TileKey key;
  std::vector<CellKey> keys;
  std::vector<NdtCell> cells;
};

}  // namespace steadymap
