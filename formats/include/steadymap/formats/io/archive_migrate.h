#pragma once
// `steadymap migrate`: rewrites an archive of any readable format in the current one (format 2),
// cell for cell the same map.
#include <cstdint>
#include <string>

namespace steadymap {

struct MigrateResult {
  int from_major = 0, from_minor = 0;  ///< Format of the input.
  std::uint64_t submaps = 0, cells = 0;
};

/// Reads `in` (format 1 or 2) and writes `out` in format kArchiveVersionMajor, one submap at a
/// time (memory: one submap): the same metadata, index and cells. The output's writer_version is
/// this program's; provenance gains `migrated_from` = "<format> <major>.<minor>, written by <the
/// input's writer_version>". Throws InputError on a bad input (nothing is written then) or output.
MigrateResult migrate_archive(const std::string& in, const std::string& out);

}  // namespace steadymap
