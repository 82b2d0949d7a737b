// The experiment's worlds and localiser profiles (config.h).
#include <cctype>
#include <filesystem>

#include <yaml-cpp/yaml.h>

#include "profiles.h"
#include "steadymap/formats/config/config_table.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/formats/config/yaml_key.h"

namespace steadymap {
namespace fs = std::filesystem;

namespace {

bool safe_name(const std::string& name) {
  if (name.empty()) return false;
  for (char c : name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  }
  return true;
}

}  // namespace

std::vector<LocalizerProfile> parse_localizer_profiles(const YAML::Node& node, const std::string& path) {
  if (!node.IsMap() || node.size() == 0) {
    throw ConfigValueError("expected a map of profile name to localize config file or 'default'");
  }
  std::vector<LocalizerProfile> out;
  for (const auto& kv : node) {
    LocalizerProfile p{yaml_key_text(kv.first, path), ""};
    if (!safe_name(p.name)) throw ConfigValueError("expected profile names of [A-Za-z0-9_-], found '" + p.name + "'");
    for (const LocalizerProfile& q : out)
      if (q.name == p.name) throw ConfigValueError("profile " + p.name + ": named twice");
    if (!kv.second.IsScalar()) throw ConfigValueError("profile " + p.name + ": expected a file name or 'default'");
    const std::string file = kv.second.as<std::string>();
    if (file != "default") {
      fs::path f(file);
      if (f.is_relative()) f = fs::path(path).parent_path() / f;  // as data_dir: from the config file's folder
      if (!fs::exists(f)) throw ConfigValueError("profile " + p.name + ": no such file: " + file);
      p.config = fs::absolute(f).lexically_normal().string();
    }
    out.push_back(p);
  }
  return out;
}

std::string world_name(const std::string& data_dir) {
  fs::path p = fs::path(data_dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

std::vector<std::string> world_dirs(const ExperimentConfig& config) {
  const std::vector<std::string> dirs = config.data_dirs.empty() ? std::vector<std::string>{config.data_dir} : config.data_dirs;
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    if (!safe_name(world_name(dirs[i])))
      throw InputError("--data " + dirs[i] + ": the folder's name names the world; expected [A-Za-z0-9_-]");
    for (std::size_t j = 0; j < i; ++j) {
      if (world_name(dirs[i]) == world_name(dirs[j]))
        throw InputError("--data: two worlds named '" + world_name(dirs[i]) + "' (" + dirs[j] + ", " + dirs[i] + "); the folder names must differ");
    }
  }
  return dirs;
}

}  // namespace steadymap
