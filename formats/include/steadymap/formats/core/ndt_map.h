#pragma once
// A whole NDT-OM map in memory: the archive's metadata and every submap, with no file behind it.
// What the map builder hands over (steadymap::ndt_om MapBuilder::finish) and what the localizer
// can run on (NdtMapView / NdtMcl from a std::shared_ptr<const NdtMap>); read_map / write_map
// (io/archive.h) convert from and to the archive (formats/SCHEMA.md) without changing a bit of the cells.
#include <cstdint>
#include <string>
#include <vector>

#include "steadymap/formats/core/map_metadata.h"

namespace steadymap {

struct NdtMap {
  ArchiveMetadata metadata;
  std::vector<Submap> submaps;  ///< Sorted by tile key (normalize()); each holds only cells of its tile.

  /// Sorts the submaps by tile key and the cells of each by cell key (what the archive stores).
  void normalize();
  /// The index of the submaps as an archive reader gives it (tile extent, cell count; no digest:
  /// the map is not a file), by key.
  std::vector<SubmapInfo> index() const;
  /// The submap of a tile, or nullptr.
  const Submap* find(const TileKey& key) const;
  std::uint64_t total_cells() const;
};

}  // namespace steadymap
