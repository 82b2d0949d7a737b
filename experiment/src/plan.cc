#include "steadymap/experiment/plan.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "steadymap/experiment/fingerprint.h"
#include "steadymap/formats/atomic_file.h"

namespace steadymap {
namespace fs = std::filesystem;

namespace {

std::string kind_name(JobKind k) { return k == JobKind::kMap ? "map" : k == JobKind::kScore ? "score" : "run"; }

}  // namespace

ExperimentPlan make_plan(const ExperimentConfig& config, const std::string& out_dir) {
  const std::vector<TraversalEntry> traversals = read_dataset_index(config.data_dir);
  ExperimentPlan plan;
  plan.out_dir = out_dir;
  const fs::path out(out_dir);
  auto threads = [&](std::vector<std::string> argv) {
    if (config.threads_per_job > 0) argv.insert(argv.end(), {"--threads", std::to_string(config.threads_per_job)});
    return argv;
  };
  for (const TraversalEntry& m : traversals) {
    if (!m.mapping) continue;
    for (const std::string& type : config.map_types) {
      ExperimentJob job;
      job.id = "map_" + m.name + "_" + type;
      job.kind = JobKind::kMap;
      job.output = (out / "maps" / (m.name + "_" + type + ".h5")).string();
      // Every map in the world frame of the data set's first traversal (that of the truth, eq. 3).
      job.argv = threads({"build", "--traversal", m.path, "--world-from", traversals.front().path, "--map-type", type, "-o", job.output});
      job.argv.insert(job.argv.end(), config.build_args.begin(), config.build_args.end());
      plan.jobs.push_back(job);
    }
  }
  for (const TraversalEntry& l : traversals) {
    if (l.mapping) continue;
    ExperimentJob job;
    job.id = "score_" + l.name;
    job.kind = JobKind::kScore;
    job.output = (out / "scores" / (l.name + ".json")).string();
    job.argv = {"partition-score", "--traversal", l.path, "--json"};
    job.stdout_is_output = true;
    job.localization_traversal = l.name;
    plan.jobs.push_back(job);
  }
  int index = 0;
  for (const TraversalEntry& m : traversals) {
    if (!m.mapping) continue;
    for (const std::string& type : config.map_types) {
      const std::string map = (out / "maps" / (m.name + "_" + type + ".h5")).string();
      for (const std::string& method : config.methods) {
        for (const TraversalEntry& l : traversals) {
          if (l.mapping) continue;
          char id[32];
          std::snprintf(id, sizeof id, "run_%03d", index);
          ExperimentJob job;
          job.id = id;
          job.kind = JobKind::kRun;
          job.map_traversal = m.name;
          job.map_type = type;
          job.method = method;
          job.localization_traversal = l.name;
          job.days_between = std::abs(l.day - m.day);
          job.reference = (fs::path(l.path) / "truth" / "poses_velodyne.tum").string();
          const fs::path dir = out / "runs" / job.id;
          job.output = (dir / "result.json").string();
          job.argv = threads({"localize", "--map", map, "--traversal", l.path, "--method", method, "--particles",
                              std::to_string(config.particles), "--seed", std::to_string(config.seed + 1000u * index),
                              "-o", (dir / "estimate.tum").string()});
          job.argv.insert(job.argv.end(), config.localize_args.begin(), config.localize_args.end());
          plan.jobs.push_back(job);
          ++index;
        }
      }
    }
  }
  return plan;
}

void write_plan_files(const ExperimentPlan& plan, const std::string& config_path, const std::string& data_override,
                      const std::string& exe) {
  fs::create_directories(plan.out_dir);
  nlohmann::json j = nlohmann::json::array();
  for (const ExperimentJob& job : plan.jobs) {
    j.push_back({{"id", job.id}, {"kind", kind_name(job.kind)}, {"command", job.argv}, {"output", job.output},
                 {"map_traversal", job.map_traversal}, {"map_type", job.map_type}, {"method", job.method},
                 {"localization_traversal", job.localization_traversal}, {"days_between", job.days_between},
                 {"reference", job.reference}});
  }
  write_text_atomically((fs::path(plan.out_dir) / "plan.json").string(), [&](std::ostream& o) { o << j.dump(2) << "\n"; });
  write_text_atomically((fs::path(plan.out_dir) / "plan.txt").string(), [&](std::ostream& o) {
    o << "# One job per line. Run every 'map' and 'score' line before the 'run' lines, e.g.\n"
      << "#   grep -v '^#' plan.txt | grep -- '--job map_\\|--job score_' | parallel -j4 && grep -- '--job run_' plan.txt | parallel -j4\n";
    for (const ExperimentJob& job : plan.jobs) {
      o << exe << " experiment --config " << config_path << (data_override.empty() ? "" : " --data " + data_override)
        << " --out " << plan.out_dir << " --job " << job.id << "\n";
    }
  });
}

bool job_done(const ExperimentJob& job) {
  return fs::exists(job.output) && stored_fingerprint(job) == job_fingerprint(job);
}

}  // namespace steadymap
