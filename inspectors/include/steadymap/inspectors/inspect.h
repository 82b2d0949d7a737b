#pragma once
// `steadymap inspect`: what an archive holds, as text for people and JSON for machines.
#include <cstdint>
#include <string>
#include <vector>

#include "steadymap/formats/archive.h"

namespace steadymap {

struct SubmapSummary {
  SubmapInfo info;
  std::uint64_t cells_with_gaussian = 0;          ///< Cells passing the archive's GaussianParams.
  std::uint64_t occupied_cells = 0;               ///< Cells with log-odds > 0.
  std::array<std::uint64_t, 3> class_points{};    ///< Points per dynamic class (S, E, D).
};

struct ArchiveSummary {
  std::string path;
  int version_major = 0, version_minor = 0;
  ArchiveMetadata metadata;
  std::vector<SubmapSummary> submaps;
  std::uint64_t total_cells = 0;
  std::uint64_t file_bytes = 0;
  bool cells_scanned = false;  ///< False: only the index was read (per-cell columns are zero).
};

/// Reads the index and, when `scan_cells`, every submap one at a time (memory: one submap).
ArchiveSummary summarize_archive(const std::string& path, bool scan_cells);
std::string summary_to_text(const ArchiveSummary& summary);
std::string summary_to_json(const ArchiveSummary& summary);

}  // namespace steadymap
