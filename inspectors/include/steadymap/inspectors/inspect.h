#pragma once
// `steadymap inspect`: what an archive holds, as text for people and JSON for machines. Per submap
// and in total: cells, cells with a Gaussian, an occupancy histogram, per-class point counts and the
// bytes its datasets take on disk. Reads one submap at a time, so any map size works.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "steadymap/formats/io/archive.h"

namespace steadymap {

/// Bins of the occupancy histogram: occupancy probability p = 1 / (1 + exp(−log_odds)) in tenths,
/// bin b holding b/10 ≤ p < (b+1)/10 (p = 1 goes to the last bin). Bin 5 starts at p = 0.5, so bins
/// 0–4 are free cells (log-odds < 0) and 5–9 occupied ones (log-odds ≥ 0; exactly 0 is "unknown"
/// and lands in bin 5).
inline constexpr int kOccupancyBins = 10;

/// The histogram bin of a log-odds value (see kOccupancyBins).
int occupancy_bin(float log_odds);

/// What the cells of one submap (or of the whole map) hold.
struct CellTotals {
  std::uint64_t cells = 0;                        ///< Cells (from the index).
  std::uint64_t cells_with_points = 0;            ///< Cells with n > 0.
  std::uint64_t cells_with_gaussian = 0;          ///< Cells passing the archive's GaussianParams.
  std::uint64_t occupied_cells = 0;               ///< Cells with log-odds > 0.
  std::array<std::uint64_t, kOccupancyBins> occupancy_histogram{};  ///< See kOccupancyBins.
  std::array<std::uint64_t, 3> class_points{};    ///< Points per dynamic class (S, E, D).
  std::uint64_t storage_bytes = 0;                ///< HDF5 storage of the cell datasets (compressed) [B].
  void add(const CellTotals& other);
};

struct SubmapSummary {
  SubmapInfo info;
  std::uint64_t cells_with_gaussian = 0;          ///< Same as totals.cells_with_gaussian (kept for callers).
  std::uint64_t occupied_cells = 0;               ///< Same as totals.occupied_cells.
  std::array<std::uint64_t, 3> class_points{};    ///< Same as totals.class_points.
  CellTotals totals;                              ///< Everything counted for this submap.
};

struct ArchiveSummary {
  std::string path;
  int version_major = 0, version_minor = 0;
  ArchiveMetadata metadata;
  std::vector<SubmapSummary> submaps;
  CellTotals totals;                              ///< Sum over submaps.
  std::uint64_t total_cells = 0;
  std::uint64_t file_bytes = 0;
  bool cells_scanned = false;  ///< False: only the index (and dataset sizes) was read; per-cell columns are zero.
};

/// Reads the index, the storage size of every submap's datasets and, when `scan_cells`, every
/// submap one at a time (memory: one submap).
ArchiveSummary summarize_archive(const std::string& path, bool scan_cells);
std::string summary_to_text(const ArchiveSummary& summary);
std::string summary_to_json(const ArchiveSummary& summary);

/// Bytes the HDF5 datasets of each submap of `index` occupy in the file at `path`
/// (H5Dget_storage_size: after compression, without HDF5's own metadata). Opens the file once.
/// Throws InputError naming the file and group if a submap group is missing.
std::vector<std::uint64_t> submap_storage_bytes(const std::string& path, const std::vector<SubmapInfo>& index);

}  // namespace steadymap
