#include "steadymap/experiment/config.h"

#include <filesystem>

#include <yaml-cpp/yaml.h>

#include "steadymap/formats/config/config_table.h"
#include "steadymap/formats/config/config_file.h"
#include "steadymap/formats/core/error.h"
#include "profiles.h"

namespace steadymap {
namespace fs = std::filesystem;

namespace {

using Table = ConfigTable<YAML::Node, YAML::Emitter>;

bool all_digits(const std::string& s, std::size_t from, std::size_t to) {
  if (from >= to) return false;
  for (std::size_t i = from; i < to; ++i) {
    if (s[i] < '0' || s[i] > '9') return false;
  }
  return true;
}

// Slurm's --mem: digits with an optional unit K, M, G or T.
bool is_slurm_memory(const std::string& v) {
  const bool unit = !v.empty() && std::string("KMGT").find(v.back()) != std::string::npos;
  return all_digits(v, 0, v.size() - (unit ? 1 : 0));
}

/// The whole number of `s` [from, to): 1 to 7 digits, else -1.
long field_value(const std::string& s, std::size_t from, std::size_t to) {
  if (to - from > 7 || !all_digits(s, from, to)) return -1;
  return std::stol(s.substr(from, to - from));
}

constexpr long kMaxSlurmTimeMinutes = 365L * 24 * 60;  ///< A year: no wall-time limit longer is meant.

// Slurm's --time, in the forms sbatch documents: minutes, minutes:seconds, hours:minutes:seconds,
// days-hours, days-hours:minutes, days-hours:minutes:seconds. The fields after the first are one or
// two digits, minutes and seconds below 60, hours below 24 after days; at most a year in all.
bool is_slurm_time(const std::string& v) {
  const std::size_t dash = v.find('-');
  long days = -1;
  std::size_t at = 0;
  if (dash != std::string::npos) {
    if ((days = field_value(v, 0, dash)) < 0) return false;
    at = dash + 1;
  }
  std::vector<long> fields;
  for (std::size_t end; at <= v.size(); at = end + 1) {
    end = std::min(v.find(':', at), v.size());
    const long f = field_value(v, at, end);
    if (f < 0 || (!fields.empty() && end - at > 2) || fields.size() == 3) return false;
    fields.push_back(f);
  }
  long minutes = 0;  // the time in whole minutes, seconds left out
  if (days >= 0) {   // days-hours[:minutes[:seconds]]
    if (fields.size() > 3 || fields[0] >= 24 || (fields.size() > 1 && fields[1] >= 60) || (fields.size() > 2 && fields[2] >= 60)) return false;
    minutes = days * 24 * 60 + fields[0] * 60 + (fields.size() > 1 ? fields[1] : 0);
  } else if (fields.size() == 3) {  // hours:minutes:seconds
    if (fields[1] >= 60 || fields[2] >= 60) return false;
    minutes = fields[0] * 60 + fields[1];
  } else {  // minutes[:seconds]
    if (fields.size() == 2 && fields[1] >= 60) return false;
    minutes = fields[0];
  }
  return minutes <= kMaxSlurmTimeMinutes;
}

ConfigCheck<std::string> matches_slurm_memory() {
  return [](const std::string& v) -> std::string {
    return is_slurm_memory(v) ? "" : "expected a size such as 4G or 500M, found '" + v + "'";
  };
}

ConfigCheck<std::string> matches_slurm_time() {
  return [](const std::string& v) -> std::string {
    return is_slurm_time(v) ? ""
                            : "expected a wall time [D-]HH:MM:SS, D-HH[:MM], MM:SS or minutes (minutes and seconds below 60, hours below 24 "
                              "after days, at most 365 days), such as 04:00:00, 1-00:00:00 or 90, found " + quote_input(v);
  };
}

/// A list of strings, written in flow style: [a, b].
void add_list(Table* t, const std::string& key, std::vector<std::string>* list, const std::string& doc,
              ConfigCheck<std::vector<std::string>> check = {}) {
  t->add(key, list, doc, "", std::move(check)).write = [list](YAML::Emitter& e) { e << YAML::Flow << *list; };
}

/// The `cluster:` section (ClusterRunConfig).
void add_cluster_keys(Table* t, ClusterRunConfig* c) {
  t->set_section_doc("cluster", "--emit slurm|parallel: one task per job of the plan");
  t->add("cluster.max_running", &c->max_running, "tasks of a stage at once: Slurm array %N, parallel -j N (0: Slurm unthrottled, parallel per core)",
         "", in_range<int>(0, 100000));
  t->add("cluster.cpus", &c->cpus, "CPUs per task (0: what the jobs keep busy: a run threads_per_job or 2, a build one more than threads_per_job)", "", in_range<int>(0, 1024));
  t->add("cluster.memory", &c->memory, "memory per task (Slurm --mem), e.g. 4G", "", matches_slurm_memory());
  t->add("cluster.time", &c->time, "wall-time limit per task (Slurm --time): [D-]HH:MM:SS, D-HH[:MM], MM:SS or minutes, at most 365 days", "", matches_slurm_time());
  t->add("cluster.partition", &c->partition, "Slurm partition (empty: the cluster's default)");
  add_list(t, "cluster.sbatch_args", &c->sbatch_args, "further sbatch options for every stage, e.g. [--account=lab]");
  t->add("cluster.max_array_size", &c->max_array_size, "the cluster's MaxArraySize: larger stages go in as several arrays", "",
         in_range<int>(1, 4000001));
}

/// Every key of the experiment file (ExperimentConfig, config.h).
Table table(ExperimentConfig& c, const std::string& path = "") {
  Table t("known: data_dir, map_types, methods, mapping_traversals, particles, seed, threads_per_job, build_args, localize_args, localizers, "
          "cluster");
  t.add("data_dir", &c.data_dir, "data set folder with a preset.json: `steadymap simulate`'s output or one written by hand (relative to this file)");
  add_list(&t, "map_types", &c.map_types, "maps built per mapping traversal", each_one_of({"baseline", "static"}));
  add_list(&t, "methods", &c.methods, "localisation methods", each_one_of({"baseline", "filtered", "static", "combined"}));
  t.add("mapping_traversals", &c.mapping_traversals, "maps from the first N mapping traversals of each world (0: all)", "",
        in_range<int>(0, 1000));
  t.add("particles", &c.particles, "particles of the default profile's runs (a profile file sets its own)", "", in_range<int>(1, 1000000));
  t.add("seed", &c.seed, "base seed; the k-th localisation traversal of a world runs with seed + 1000 k (paired)");
  t.add("threads_per_job", &c.threads_per_job, "--threads given to each job (0: the job's default)", "", in_range<int>(0, 256));
  add_list(&t, "build_args", &c.build_args, "extra arguments for `steadymap build`");
  add_list(&t, "localize_args", &c.localize_args, "extra arguments for `steadymap localize`, parsed by it at plan time");
  t.add_entry({"localizers", "localiser profiles {name: localize config file (relative to this file) or default}", "",
               [&c, path](const YAML::Node& n) { c.localizers = parse_localizer_profiles(n, path); },
               [&c](YAML::Emitter& e) {
                 e << YAML::Flow << YAML::BeginMap;
                 for (const LocalizerProfile& p : c.localizers) e << YAML::Key << p.name << YAML::Value << (p.config.empty() ? "default" : p.config);
                 e << YAML::EndMap;
               }});
  add_cluster_keys(&t, &c.cluster);
  return t;
}

}  // namespace

ExperimentConfig read_experiment_config(const std::string& path, bool require_data_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(read_config_file(path, "experiment configuration"));
  } catch (const YAML::Exception& e) {
    throw InputError(located(path, "line " + std::to_string(e.mark.line + 1), std::string("not valid YAML: ") + e.msg));
  }
  if (!root.IsMap()) throw InputError(located(path, "", "expected a YAML mapping of experiment settings"));
  ExperimentConfig c;
  table(c, path).read(root, path);
  if (c.data_dir.empty() && require_data_dir) throw InputError(located(path, "key 'data_dir'", "required: a data set folder (`steadymap simulate`'s output, or a preset.json written by hand)"));
  if (!c.data_dir.empty() && fs::path(c.data_dir).is_relative()) c.data_dir = (fs::path(path).parent_path() / c.data_dir).lexically_normal().string();
  return c;
}

std::string ClusterRunConfig::validate() const {
  if (max_running < 0) return "cluster.max_running must be >= 0";
  if (cpus < 0) return "cluster.cpus must be >= 0";
  if (max_array_size < 1) return "cluster.max_array_size must be >= 1";
  if (std::string e = matches_slurm_memory()(memory); !e.empty()) return "cluster.memory: " + e;
  if (std::string e = matches_slurm_time()(time); !e.empty()) return "cluster.time: " + e;
  return "";
}

std::string dump_experiment_config_yaml(const ExperimentConfig& config) {
  ExperimentConfig copy = config;
  return table(copy).dump("steadymap experiment configuration (--config): every setting with its effective value.");
}

}  // namespace steadymap
