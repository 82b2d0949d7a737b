#pragma once
// `steadymap merge A.h5 B.h5 … -o M.h5`: NDT-OM maps of one world frame, voxel size and tiling
// (e.g. one per traversal, built on different machines) into one map, submap by submap: memory
// holds one submap of every input at a time. Cells are fused with the builder's rules
// (ndt_om/map_merge.h); the output is written to a temporary file renamed into place.
//
// Refused with an InputError naming the input, the object and both values (`steadymap merge` exits
// 2): another archive format major (schema), voxel size, tiling or world frame
// (formats/io/archive_compare.h), other map classes δm, occupancy or Gaussian constants, other
// builder settings (carving, ray bundles, free cells, dropping statistics: the `map` section of the
// inputs' recorded mapper_config), a traversal in two inputs (its points would count twice), the
// output among the inputs.
//
// Provenance: sources are every input's, in input order; /provenance keeps created_by, the command
// line, `merged_inputs` (path, traversals and cell count of each input) and every entry of input i
// as "input_<ii>.<key>" (its mapper_config only where it differs from the first input's, which the
// merged map records as its own).
#include <cstddef>
#include <string>
#include <vector>

namespace steadymap {

struct MergeOptions {
  std::vector<std::string> inputs;  ///< Archives, fused in this order (at least one).
  std::string output;               ///< Archive path (.h5).
  std::string command_line;         ///< Recorded in the provenance.
};

struct MergeSummary {
  std::size_t inputs = 0, submaps = 0, cells = 0;
  std::size_t cells_in = 0;  ///< Cells of all inputs together (cells of one key in several inputs count each).
  double seconds = 0.0;
  double peak_rss_mb = 0.0;  ///< VmHWM of the process.
};

/// Runs the merge. Throws InputError when the inputs cannot be merged (see above) or cannot be read.
MergeSummary merge_maps(const MergeOptions& options);

}  // namespace steadymap
