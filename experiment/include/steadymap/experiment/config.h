#pragma once
// The experiment's settings (YAML, read at the edge); the data sets it runs on, each a folder with
// a preset.json, are read by dataset_index.h.
#include <cstdint>
#include <string>
#include <vector>

namespace steadymap {

/// A localiser profile of the experiment: a name for the tables and the `localize --config` file
/// it runs with (empty: the localiser's defaults, the `steadymap` profile).
struct LocalizerProfile {
  std::string name;
  std::string config;
};

/// How `--emit slurm|parallel` runs a plan's jobs (YAML section `cluster:`); one task is one job.
struct ClusterRunConfig {
  /// Tasks of a stage at once: Slurm's array throttle %N, GNU parallel's -j N. 0: Slurm does not
  /// throttle; parallel runs one task per cpus-per-task cores of the machine.
  int max_running = 0;
  /// CPUs per task (Slurm --cpus-per-task). 0: what the stage's jobs keep busy (a run threads_per_job,
  /// 2 when unset; a build one more than threads_per_job: it reads scans on a thread of its own).
  int cpus = 0;
  std::string memory = "4G";      ///< Memory per task (Slurm --mem: a number with K, M, G or T).
  /// Wall-time limit per task (Slurm --time): [D-]HH:MM:SS, D-HH[:MM], MM:SS or minutes; minutes and
  /// seconds below 60, hours below 24 after days, at most 365 days.
  std::string time = "04:00:00";
  std::string partition;          ///< Slurm partition (--partition); empty: the cluster's default.
  std::vector<std::string> sbatch_args;  ///< Further sbatch options for every stage, e.g. [--account=lab].
  /// The cluster's MaxArraySize (`scontrol show config`): a stage with more tasks goes in as several
  /// arrays of at most this many.
  int max_array_size = 1001;
  /// Empty when valid, else a message naming the first bad field.
  std::string validate() const;
};

struct ExperimentConfig {
  std::string data_dir;        ///< A data set: a folder with preset.json (dataset_index.h), e.g. `steadymap simulate`'s output.
  /// Several worlds (data sets), each a folder with its preset.json; empty: {data_dir}. The
  /// world's name in the tables is its folder's name.
  std::vector<std::string> data_dirs;
  /// The profiles every run of the matrix is made with (YAML `localizers: {name: FILE | default}`,
  /// in file order; a relative FILE from the config file's folder, as data_dir).
  std::vector<LocalizerProfile> localizers{{"steadymap", ""}};
  std::vector<std::string> map_types{"baseline", "static"};
  std::vector<std::string> methods{"baseline", "filtered", "static", "combined"};
  /// Maps from the first N mapping traversals of each world (in preset.json order); 0: all. A
  /// matrix that does not fit a session keeps every method, map type and localisation traversal.
  int mapping_traversals = 0;
  int particles = 500;         ///< Particles of the `default` profile's runs (a profile file sets its own).
  /// Base seed: the k-th localisation traversal of a world runs with seed + 1000·k, whatever the map
  /// type, method and profile (the pairs of a paired difference share it).
  std::uint64_t seed = 1;
  int threads_per_job = 0;     ///< --threads given to each job (0: the job's default).
  std::vector<std::string> build_args;     ///< Extra arguments for `steadymap build`.
  /// Extra arguments for `steadymap localize`; the localize command parses the runs' command lines at
  /// plan time (refuse_runs_the_localizer_rejects, plan_checks.h).
  std::vector<std::string> localize_args;
  ClusterRunConfig cluster;                   ///< --emit slurm|parallel: resources and throttle per task.
};

/// The worlds of a config: data_dirs, else {data_dir}; names (folder names) must differ.
std::vector<std::string> world_dirs(const ExperimentConfig& config);
std::string world_name(const std::string& data_dir);

/// Reads an experiment YAML file (keys as in ExperimentConfig; data_dir relative to the file, and
/// optional when the caller supplies it). Unknown keys, keys given twice and bad values are
/// InputErrors naming the file, the key and its line.
ExperimentConfig read_experiment_config(const std::string& path, bool require_data_dir = true);
/// The settings as commented YAML (every key with its doc), which read_experiment_config reads back.
std::string dump_experiment_config_yaml(const ExperimentConfig& config);

}  // namespace steadymap
