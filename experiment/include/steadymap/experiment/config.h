#pragma once
// The experiment's settings (YAML, read at the edge) and the data set it runs on (the traversals of
// `steadymap simulate`, from <data_dir>/preset.json).
#include <cstdint>
#include <string>
#include <vector>

namespace steadymap {

struct ExperimentConfig {
  std::string data_dir;        ///< Output folder of `steadymap simulate` (holds preset.json).
  std::vector<std::string> map_types{"baseline", "static"};
  std::vector<std::string> methods{"baseline", "filtered", "static", "combined"};
  int particles = 500;         ///< Particles per localisation run.
  std::uint64_t seed = 1;      ///< Base seed; each run derives its own from it and its index.
  int threads_per_job = 0;     ///< --threads given to each job (0: the job's default).
  std::vector<std::string> build_args;     ///< Extra arguments for `steadymap build`.
  std::vector<std::string> localize_args;  ///< Extra arguments for `steadymap localize`.
};

/// Reads an experiment YAML file (keys as in ExperimentConfig; data_dir relative to the file, and
/// optional when the caller supplies it). Unknown keys, keys given twice and bad values are
/// InputErrors naming the file, the key and its line.
ExperimentConfig read_experiment_config(const std::string& path, bool require_data_dir = true);
/// The settings as commented YAML (every key with its doc), which read_experiment_config reads back.
std::string dump_experiment_config_yaml(const ExperimentConfig& config);

struct TraversalEntry {
  std::string name;   ///< e.g. 2019-01-10-11-46-21-radar-oxford-10k
  std::string path;   ///< Folder of the traversal.
  int day = 0;        ///< Days since the first traversal's day.
  bool mapping = false;
};

/// The traversals of a simulated data set, from <data_dir>/preset.json.
std::vector<TraversalEntry> read_dataset_index(const std::string& data_dir);

}  // namespace steadymap
