#include "steadymap/experiment/config.h"

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "steadymap/formats/error.h"
#include "steadymap/formats/yaml_key.h"

namespace steadymap {
namespace fs = std::filesystem;

namespace {

template <typename T>
void read_if(const YAML::Node& node, const char* key, T* value, const std::string& path) {
  if (!node[key]) return;
  try {
    *value = node[key].as<T>();
  } catch (const YAML::Exception& e) {
    throw InputError(located(path, std::string("key '") + key + "'", std::string("wrong type: ") + e.what()));
  }
}

}  // namespace

ExperimentConfig read_experiment_config(const std::string& path, bool require_data_dir) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw InputError(located(path, "line " + std::to_string(e.mark.line + 1), std::string("not valid YAML: ") + e.msg));
  }
  if (!root.IsMap()) throw InputError(located(path, "", "expected a YAML mapping of experiment settings"));
  static const char* kKeys[] = {"data_dir", "map_types", "methods", "particles", "seed", "threads_per_job", "build_args", "localize_args", "localizers"};
  for (const auto& kv : root) {
    const std::string key = yaml_key_text(kv.first, path);
    bool known = false;
    for (const char* k : kKeys) known |= key == k;
    if (!known) throw InputError(located(path, "key '" + key + "'", "unknown setting (known: data_dir, map_types, methods, particles, seed, threads_per_job, build_args, localize_args)"));
  }
  ExperimentConfig c;
  read_if(root, "data_dir", &c.data_dir, path);
  read_if(root, "map_types", &c.map_types, path);
  read_if(root, "methods", &c.methods, path);
  read_if(root, "particles", &c.particles, path);
  read_if(root, "seed", &c.seed, path);
  read_if(root, "threads_per_job", &c.threads_per_job, path);
  read_if(root, "build_args", &c.build_args, path);
  read_if(root, "localize_args", &c.localize_args, path);
  if (c.data_dir.empty() && require_data_dir) throw InputError(located(path, "key 'data_dir'", "required: the folder written by `steadymap simulate`"));
  if (!c.data_dir.empty() && fs::path(c.data_dir).is_relative()) c.data_dir = (fs::path(path).parent_path() / c.data_dir).lexically_normal().string();
  for (const std::string& t : c.map_types)
    if (t != "baseline" && t != "static") throw InputError(located(path, "map_types", "expected baseline or static, found '" + t + "'"));
  for (const std::string& m : c.methods)
    if (m != "baseline" && m != "filtered" && m != "static" && m != "combined")
      throw InputError(located(path, "methods", "expected baseline, filtered, static or combined, found '" + m + "'"));
  if (c.particles <= 0) throw InputError(located(path, "particles", "expected a positive count"));
  return c;
}

std::vector<TraversalEntry> read_dataset_index(const std::string& data_dir) {
  const std::string path = (fs::path(data_dir) / "preset.json").string();
  std::ifstream in(path);
  if (!in) throw InputError(located(path, "", "cannot open the data set index (run `steadymap simulate` first)"));
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(located(path, "", std::string("not valid JSON: ") + e.what()));
  }
  std::vector<TraversalEntry> out;
  if (!j.contains("traversals") || !j["traversals"].is_array()) throw InputError(located(path, "traversals", "expected an array"));
  for (std::size_t i = 0; i < j["traversals"].size(); ++i) {
    const auto& t = j["traversals"][i];
    try {
      TraversalEntry e;
      e.name = t.at("name").get<std::string>();
      e.day = t.at("day").get<int>();
      e.mapping = t.at("mapping").get<bool>();
      e.path = (fs::path(data_dir) / e.name).string();
      out.push_back(e);
    } catch (const nlohmann::json::exception& e) {
      throw InputError(located(path, "traversals[" + std::to_string(i) + "]", std::string("expected name, day, mapping: ") + e.what()));
    }
  }
  return out;
}

}  // namespace steadymap
