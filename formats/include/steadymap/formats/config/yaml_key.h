#pragma once
// The text of a YAML mapping key, for the YAML readers of every module (config files, label
// tables, experiment settings). A template over the node type, so that formats itself does not
// depend on yaml-cpp.
#include <string>

#include "steadymap/formats/core/error.h"

namespace steadymap {

/// A scalar key as text; a sequence or mapping used as a key ("[a]: 1") is refused with its line.
template <class YamlNode>
std::string yaml_key_text(const YamlNode& key, const std::string& file) {
  if (!key.IsScalar()) {
    throw InputError(located(file, "line " + std::to_string(key.Mark().line + 1),
                             "expected a key name, found a YAML sequence or mapping as a key"));
  }
  return key.Scalar();
}

}  // namespace steadymap
