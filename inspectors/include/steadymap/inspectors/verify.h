#pragma once
// `steadymap verify`: is a map archive intact? Structure (every object, attribute and dataset read,
// so that every HDF5 checksum is verified; format 2's layout rules), every submap's digest, and
// the values the builder can produce: finite statistics, positive semi-definite scatter where the
// cell has a Gaussian's worth of points, counts consistent with the keys and the classes, cells
// inside their submap, keys sorted and unique. Reads one submap at a time (memory: one submap).
#include <cstdint>
#include <string>
#include <vector>

namespace steadymap {

enum class VerifyStatus {
  clean = 0,       ///< Exit 0: every check passed.
  damaged = 1,     ///< Exit 1: an archive (or an HDF5 file that claims to be one) with problems.
  unreadable = 2,  ///< Exit 2: missing, not HDF5, not a steadymap archive, or of an unknown major version.
};

struct VerifyProblem {
  std::string where;  ///< e.g. "/submaps/0_0_0 row 12 (cell 3, 4, 16)".
  std::string what;   ///< What is wrong: expected vs found.
};

struct VerifyConfig {
  std::size_t max_listed_problems = 20;  ///< Problems listed in full; the rest are only counted.
  /// PSD tolerance: an eigenvalue of a cell's scatter may be as low as −psd_tolerance · (the
  /// largest |entry| of the scatter): float32 rounding of an exactly rank-deficient matrix.
  double psd_tolerance = 1e-5;
  /// A mean offset may lie this far outside its cell [m] (float32 rounding).
  double mean_tolerance_m = 1e-4;
};

struct VerifyReport {
  std::string path;
  VerifyStatus status = VerifyStatus::clean;
  int version_major = 0, version_minor = 0;
  std::uint64_t submaps = 0;           ///< Submaps in the index.
  std::uint64_t submaps_checked = 0;   ///< Submaps whose cells were read (digest and values checked).
  std::uint64_t cells_checked = 0;
  std::uint64_t digests_checked = 0;   ///< Format 2: submap digests recomputed and matched.
  std::uint64_t objects = 0, datasets_read = 0, attributes_read = 0;
  std::uint64_t problem_count = 0;     ///< All problems, listed or not.
  std::vector<VerifyProblem> problems; ///< The first max_listed_problems.
  int exit_code() const { return static_cast<int>(status); }
};

/// Checks the archive at `path`; never throws for a bad file (the report says what is wrong).
VerifyReport verify_archive(const std::string& path, const VerifyConfig& config = {});

std::string verify_to_text(const VerifyReport& report);
std::string verify_to_json(const VerifyReport& report);
const char* to_string(VerifyStatus status);

}  // namespace steadymap
