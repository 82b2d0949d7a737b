#pragma once
// The `localizers:` map of an experiment file, read by the config table's `localizers` entry (config.cc).
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "steadymap/experiment/config.h"

namespace steadymap {

/// `localizers: {name: FILE | default}` in file order. A relative FILE is taken from the folder of
/// the config file `path` (as data_dir); `default` is the localiser's defaults. Throws InputError
/// on a missing file, a name that is not [A-Za-z0-9_-]+, or no profile.
std::vector<LocalizerProfile> parse_localizer_profiles(const YAML::Node& node, const std::string& path);

}  // namespace steadymap
