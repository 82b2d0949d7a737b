#pragma once
// `steadymap config dump build|localize`: every key of a configuration with its default,
// as commented YAML that the command's --config reads back unchanged. `localize --print-config`
// (and the config table of the configuration readers, once it lands) can reuse the same printers.
#include <string>

#include "steadymap/localizer/ndt_mcl_config.h"

namespace steadymap {

/// The `localizer:` section of a localize --config file for `config` (defaults: NdtMclConfig{}),
/// one key per line with its unit and meaning as a comment.
std::string localize_config_to_commented_yaml(const NdtMclConfig& config = {});
/// The build / partition-score defaults: pipeline/config/build_default.yaml as shipped (a test
/// holds it equal to the built-in defaults).
std::string build_config_defaults_yaml();

}  // namespace steadymap
