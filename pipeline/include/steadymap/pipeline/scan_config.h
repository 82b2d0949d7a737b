#pragma once
// How the scans of a traversal are prepared, for `build` and `localize` alike: the partition f_d
// and its label table, the auto labeller, the deskew. The sections partition, auto_labels, ground,
// cluster and tracker and the keys build.deskew and build.scan_period of a config file: the build's
// (mapper_config.h, which adds the map's sections) and localize's (localize_config.h, which adds
// the localizer's). Part of the installed steadymap::localize target.
#include <string>

#include "steadymap/partition/auto_labels.h"
#include "steadymap/partition/partition.h"

namespace steadymap {

struct ScanConfig {
  PartitionConfig partition;  ///< f_d. Default: semantic filter when labels exist, no dynamic filter (the paper's maps).
  std::string label_table;    ///< Label table file; empty = the built-in SemanticKITTI table.
  /// The auto labeller (`--labels auto`, and the default for traversals without labels); it segments
  /// and clusters with partition.dynamic's ground and cluster settings.
  AutoLabelConfig auto_labels;
  bool deskew = true;         ///< Place each point with the pose at its own time (azimuth within the sweep).
  double scan_period = 0.05;  ///< Sweep duration used for deskewing [s] (HDL-32E at 20 Hz).
  ScanConfig() { partition.dynamic_filter = false; }
  /// Empty when valid, else a message naming the first bad field.
  std::string validate() const;
};

}  // namespace steadymap
