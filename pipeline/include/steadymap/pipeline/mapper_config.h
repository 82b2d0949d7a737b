#pragma once
// Every tunable of `steadymap build` in one aggregate, read from an optional YAML file (--config).
// All keys are optional; unknown keys and keys given twice are errors. The effective configuration is written, as YAML,
// into the archive's provenance. See pipeline/config/build_default.yaml for every key and default.
// It aggregates the NDT-OM builder's and the partition's settings plus the build's own (deskew),
// so it is the build job's config; `localize` reads its partition and deskew keys too.
#include <string>

#include "steadymap/ndt_om/ndt_om_builder.h"
#include "steadymap/partition/auto_labels.h"
#include "steadymap/partition/partition.h"

namespace steadymap {

struct MapperConfig {
  /// Voxels, submaps, occupancy, Gaussians, traversal threads. One thread reads, partitions and
  /// deskews the scans while the map is built; the ray traversal, most of the building, is split on
  /// num_threads = 2 threads by default (1.3× the scans per second of 1 on 2 cores, docs/RESULTS.md).
  NdtOmConfig map;
  PartitionConfig partition;    ///< f_d for mapping. Default: semantic filter when labels exist, no dynamic filter (the paper's maps).
  std::string label_table;      ///< Label table file; empty = the built-in SemanticKITTI table.
  /// The auto labeller (`--labels auto`, and the default for traversals without labels); it segments
  /// and clusters with partition.dynamic's ground and cluster settings.
  AutoLabelConfig auto_labels;
  bool deskew = true;           ///< Place each point with the pose at its own time (azimuth within the sweep).
  double scan_period = 0.05;    ///< Sweep duration used for deskewing [s] (HDL-32E at 20 Hz).
  MapperConfig() {
    partition.dynamic_filter = false;
    map.num_threads = 2;
  }
  std::string validate() const;
};

/// Reads a YAML file over the defaults. Throws InputError naming the file and the key.
MapperConfig load_mapper_config(const std::string& path);
/// Parses YAML text over `base`; `source` names it in errors.
MapperConfig parse_mapper_config(const std::string& yaml_text, const std::string& source, MapperConfig base = {});
/// The configuration as YAML (every key), parseable by parse_mapper_config. Without
/// `with_threads` the map.num_threads key is left out (the map does not depend on it: archives
/// and checkpoint fingerprints stay the same whatever the thread count).
std::string mapper_config_to_yaml(const MapperConfig& config, bool with_threads = true);
/// The configuration as commented YAML (every key with its doc and unit), for `config dump` and
/// --print-config; parse_mapper_config reads it back. Not what archives record (that is
/// mapper_config_to_yaml, whose bytes enter checkpoint fingerprints).
std::string dump_mapper_config_yaml(const MapperConfig& config);

}  // namespace steadymap
