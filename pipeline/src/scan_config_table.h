#pragma once
// Internal: the config-table keys of ScanConfig, in the order of pipeline/config/build_default.yaml
// (sections partition, auto_labels, ground, cluster, tracker; build.deskew, build.scan_period).
#include <yaml-cpp/yaml.h>

#include "steadymap/formats/config/config_table.h"
#include "steadymap/pipeline/scan_config.h"

namespace steadymap {

using ScanConfigTable = ConfigTable<YAML::Node, YAML::Emitter>;
/// Adds the keys of *c to *t (t holds pointers into c).
void add_scan_config_keys(ScanConfigTable* t, ScanConfig* c);

}  // namespace steadymap
