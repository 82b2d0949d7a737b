#pragma once
// Every tunable of `steadymap build` in one aggregate, read from an optional YAML file (--config).
// All keys are optional; unknown keys and keys given twice are errors. The effective configuration is written, as YAML,
// into the archive's provenance. See pipeline/config/build_default.yaml for every key and default.
// It is the NDT-OM builder's settings plus how the scans are prepared (ScanConfig: partition,
// labels, deskew), which `localize` reads from its own config file too.
#include <string>

#include "steadymap/ndt_om/ndt_om_builder.h"
#include "steadymap/pipeline/scan_config.h"

namespace steadymap {

/// The build's config: the map's (the NDT-OM builder) and how scans are prepared (ScanConfig).
struct MapperConfig : ScanConfig {
  /// Voxels, submaps, occupancy, Gaussians, traversal threads. One thread reads, partitions and
  /// deskews the scans while the map is built; the ray traversal, most of the building, is split on
  /// num_threads = 2 threads by default (1.3× the scans per second of 1 on 2 cores, docs/RESULTS.md).
  NdtOmConfig map;
  MapperConfig() { map.num_threads = 2; }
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
