#include "steadymap/experiment/config.h"

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "steadymap/formats/config_table.h"
#include "steadymap/formats/error.h"
#include "profiles.h"

namespace steadymap {
namespace fs = std::filesystem;

namespace {

using Table = ConfigTable<YAML::Node, YAML::Emitter>;

/// A list of strings, written in flow style: [a, b].
void add_list(Table* t, const std::string& key, std::vector<std::string>* list, const std::string& doc,
              ConfigCheck<std::vector<std::string>> check = {}) {
  t->add(key, list, doc, "", std::move(check)).write = [list](YAML::Emitter& e) { e << YAML::Flow << *list; };
}

/// Every key of the experiment file (ExperimentConfig, config.h).
Table table(ExperimentConfig& c, const std::string& path = "") {
  Table t("known: data_dir, map_types, methods, mapping_traversals, particles, seed, threads_per_job, build_args, localize_args, localizers");
  t.add("data_dir", &c.data_dir, "output folder of `steadymap simulate` (relative to this file)");
  add_list(&t, "map_types", &c.map_types, "maps built per mapping traversal", each_one_of({"baseline", "static"}));
  add_list(&t, "methods", &c.methods, "localisation methods", each_one_of({"baseline", "filtered", "static", "combined"}));
  t.add("mapping_traversals", &c.mapping_traversals, "maps from the first N mapping traversals of each world (0: all)", "",
        in_range<int>(0, 1000));
  t.add("particles", &c.particles, "particles of the default profile's runs (a profile file sets its own)", "", in_range<int>(1, 1000000));
  t.add("seed", &c.seed, "base seed; the k-th localisation traversal of a world runs with seed + 1000 k (paired)");
  t.add("threads_per_job", &c.threads_per_job, "--threads given to each job (0: the job's default)", "", in_range<int>(0, 256));
  add_list(&t, "build_args", &c.build_args, "extra arguments for `steadymap build`");
  add_list(&t, "localize_args", &c.localize_args, "extra arguments for `steadymap localize`");
  t.add_entry({"localizers", "localiser profiles {name: localize config file (relative to this file) or default}", "",
               [&c, path](const YAML::Node& n) { c.localizers = parse_localizer_profiles(n, path); },
               [&c](YAML::Emitter& e) {
                 e << YAML::Flow << YAML::BeginMap;
                 for (const LocalizerProfile& p : c.localizers) e << YAML::Key << p.name << YAML::Value << (p.config.empty() ? "default" : p.config);
                 e << YAML::EndMap;
               }});
  return t;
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
  ExperimentConfig c;
  table(c, path).read(root, path);
  if (c.data_dir.empty() && require_data_dir) throw InputError(located(path, "key 'data_dir'", "required: the folder written by `steadymap simulate`"));
  if (!c.data_dir.empty() && fs::path(c.data_dir).is_relative()) c.data_dir = (fs::path(path).parent_path() / c.data_dir).lexically_normal().string();
  return c;
}

std::string dump_experiment_config_yaml(const ExperimentConfig& config) {
  ExperimentConfig copy = config;
  return table(copy).dump("steadymap experiment configuration (--config): every setting with its effective value.");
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
