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

#include "steadymap/formats/core/map_metadata.h"
#include "steadymap/formats/core/ndt_map.h"

namespace steadymap {

inline constexpr const char* kArchiveFormatName = "steadymap-ndtom";
inline constexpr int kArchiveVersionMajor = 2;       ///< What the writer writes.
inline constexpr int kArchiveVersionMinor = 1;
inline constexpr int kArchiveOldestReadableMajor = 1;  ///< Readers accept majors 1 to kArchiveVersionMajor.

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

/// Reads every submap of an archive into memory (InputError as ArchiveReader).
NdtMap read_map(const std::string& path);
/// Writes the map as an archive (atomically, as write_archive).
void write_map(const std::string& path, const NdtMap& map);

}  // namespace steadymap
