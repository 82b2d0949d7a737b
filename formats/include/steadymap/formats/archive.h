#pragma once
// The NDT-OM submap archive (HDF5, format 2.1, documented object by object in formats/SCHEMA.md).
// Writing streams submap by submap into a temporary file that is renamed into place on commit();
// reading loads the root metadata and the submap index at open and submaps only when asked, and
// reads format 1 archives too. Format 2 checksums every HDF5 structure and keeps a digest per submap.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "steadymap/formats/cell_key.h"
#include "steadymap/formats/dynamic_class.h"
#include "steadymap/formats/ndt_cell.h"
#include "steadymap/formats/pose.h"

namespace steadymap {

inline constexpr const char* kArchiveFormatName = "steadymap-ndtom";
inline constexpr int kArchiveVersionMajor = 2;       ///< What the writer writes.
inline constexpr int kArchiveVersionMinor = 1;
inline constexpr int kArchiveOldestReadableMajor = 1;  ///< Readers accept majors 1 to kArchiveVersionMajor.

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

/// Everything the root of an archive says about the map.
struct ArchiveMetadata {
  std::string writer_version;                ///< Filled by the writer when empty.
  double voxel_size = 0.6;                   ///< Cell edge [m].
  Tiling tiling;                             ///< Submap size and origin.
  ClassSet map_classes = ClassSet::all();    ///< δm: dynamic classes whose points went into the map.
  OccupancyParams occupancy;
  GaussianParams gaussian;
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

/// HDF5 group name of a submap: "x_y_z", e.g. "0_-1_0".
std::string submap_group_name(const TileKey& key);

/// Streams submaps into a new archive. Nothing appears at `path` until commit() succeeds; if the
/// writer is destroyed without commit (an exception, a crash) the temporary file is removed or,
/// after SIGKILL, left under a ".tmp-" name that no reader opens.
class ArchiveWriter {
 public:
  ArchiveWriter(const std::string& path, const ArchiveMetadata& metadata);
  ~ArchiveWriter();
  ArchiveWriter(const ArchiveWriter&) = delete;
  ArchiveWriter& operator=(const ArchiveWriter&) = delete;

  /// Writes one submap (cells are sorted by key first). Each tile key at most once; every cell
  /// must belong to this tile (InputError otherwise).
  void add_submap(Submap submap);
  /// Writes the index, closes, fsyncs and renames into place.
  void commit();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Reads an archive: metadata and index at open, submaps lazily.
class ArchiveReader {
 public:
  /// Throws InputError (file, object, expected vs found) for anything but a valid 1.x or 2.x
  /// archive. The superblock is validated before libhdf5 parses the file (check_superblock).
  explicit ArchiveReader(const std::string& path);
  ~ArchiveReader();
  ArchiveReader(ArchiveReader&&) noexcept;
  ArchiveReader& operator=(ArchiveReader&&) noexcept;

  const std::string& path() const;
  const ArchiveMetadata& metadata() const;
  int version_major() const;
  int version_minor() const;
  const std::vector<SubmapInfo>& index() const;
  /// The index entry of a tile, or nullptr if the archive has no such submap.
  const SubmapInfo* find(const TileKey& key) const;
  /// The tile that covers p (world frame) — whether or not the archive has it.
  TileKey tile_at(const Eigen::Vector3d& p_world) const;
  /// Reads a submap's cells (validating shapes, types, checksums and, in format 2, the submap's
  /// digest: InputError naming the file, the submap and the expected and found digests). Throws if absent.
  Submap load_submap(const TileKey& key) const;
  std::uint64_t total_cells() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Convenience: writes a whole map (submaps in any order).
void write_archive(const std::string& path, const ArchiveMetadata& metadata, std::vector<Submap> submaps);

/// For programs that write archives: call first in main(), before any HDF5 use. HDF5 (1.10 to at
/// least 1.14) keeps a file whose close failed (disk full, I/O error) in its id table and crashes
/// closing it again in its atexit handler; skipping that handler turns the crash into the clean
/// error the writer already reported. Every archive is closed explicitly, so nothing is lost.
void skip_hdf5_exit_cleanup();

}  // namespace steadymap
