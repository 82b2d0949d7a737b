#pragma once
// The --config file of `steadymap localize`: YAML with a `localizer:` section for NdtMclConfig
// (keys nested as in the struct, e.g. localizer: {motion: {x: {trans_coeff: 0.1}}}) and optionally
// the mapper's partition sections (partition, ground, cluster, tracker), which are handed to the
// build configuration's own parser (parse_mapper_config). Unknown keys and keys given twice are
// errors.
#include <string>

#include "steadymap/localizer/ndt_mcl_config.h"

namespace steadymap {

/// The localizer config and the partition keys of a --config file, over the defaults.
struct LocalizeConfig {
  NdtMclConfig mcl;
  std::string mapper_yaml;  ///< The file's other sections (partition, ground, cluster, tracker), as YAML.
};
/// Reads the YAML file: section `localizer` (see the keys in localize_config.cc), the rest is for
/// the mapper's partition config. Throws InputError naming the file and the key.
LocalizeConfig load_localize_config(const std::string& path);
/// Parses YAML text as load_localize_config does; `source` names it in errors.
LocalizeConfig parse_localize_config(const std::string& yaml_text, const std::string& source);
/// The configuration as commented YAML: the `localizer:` section (every key with its doc and unit),
/// then the partition sections as given. parse_localize_config reads it back.
std::string dump_localize_config_yaml(const LocalizeConfig& config);

}  // namespace steadymap
