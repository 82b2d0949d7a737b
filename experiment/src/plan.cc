#include "steadymap/experiment/plan.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "steadymap/experiment/fingerprint.h"
#include "steadymap/formats/atomic_file.h"
#include "shell.h"

namespace steadymap {
namespace fs = std::filesystem;

namespace {

std::string kind_name(JobKind k) {
  return k == JobKind::kMap ? "map" : k == JobKind::kScore ? "score" : k == JobKind::kRun ? "run" : "merge";
}

}  // namespace

namespace {

/// The mapping traversals the plan builds maps from: the first config.mapping_traversals (0: all).
std::vector<TraversalEntry> mapping_traversals(const ExperimentConfig& config, const std::vector<TraversalEntry>& traversals) {
  std::vector<TraversalEntry> out;
  for (const TraversalEntry& t : traversals) {
    if (t.mapping && (config.mapping_traversals == 0 || static_cast<int>(out.size()) < config.mapping_traversals)) out.push_back(t);
  }
  return out;
}

}  // namespace

ExperimentPlan make_plan(const ExperimentConfig& config, const std::string& out_dir) {
  ExperimentPlan plan;
  plan.out_dir = out_dir;
  const fs::path out(out_dir);
  auto threads = [&](std::vector<std::string> argv) {
    if (config.threads_per_job > 0) argv.insert(argv.end(), {"--threads", std::to_string(config.threads_per_job)});
    return argv;
  };
  // Cores a job keeps busy: a build reads scans on a thread of its own beside its traversal threads
  // (at most 2, 2 by default); localize scores on threads_per_job threads (2 by default) beside its
  // scan preparation.
  const int build_cpus = 1 + (config.threads_per_job > 0 ? std::min(2, config.threads_per_job) : 2);
  const int run_cpus = config.threads_per_job > 0 ? config.threads_per_job : 2;
  const std::vector<std::string> worlds = world_dirs(config);
  std::vector<std::vector<TraversalEntry>> traversals_of;
  for (const std::string& dir : worlds) traversals_of.push_back(read_dataset_index(dir));
  // Preparation: maps, filter scores and ground truths of every world.
  for (std::size_t w = 0; w < worlds.size(); ++w) {
    const std::string world = world_name(worlds[w]);
    const std::vector<TraversalEntry>& traversals = traversals_of[w];
    const fs::path wout = out / world;
    for (const TraversalEntry& m : mapping_traversals(config, traversals)) {
      for (const std::string& type : config.map_types) {
        ExperimentJob job;
        job.id = "map_" + world + "_" + m.name + "_" + type;
        job.kind = JobKind::kMap;
        job.world = world;
        job.output = (wout / "maps" / (m.name + "_" + type + ".h5")).string();
        // Every map in the world frame of the data set's first traversal (that of the truth, eq. 3).
        job.argv = threads({"build", "--traversal", m.path, "--world-from", traversals.front().path, "--map-type", type, "-o", job.output});
        job.argv.insert(job.argv.end(), config.build_args.begin(), config.build_args.end());
        job.cpus = build_cpus;
        plan.jobs.push_back(job);
      }
    }
    for (const TraversalEntry& l : traversals) {
      if (l.mapping) continue;
      ExperimentJob job;
      job.id = "score_" + world + "_" + l.name;
      job.kind = JobKind::kScore;
      job.world = world;
      job.output = (wout / "scores" / (l.name + ".json")).string();
      job.argv = {"partition-score", "--traversal", l.path, "--json"};
      job.stdout_is_output = true;
      job.localization_traversal = l.name;
      plan.jobs.push_back(job);
    }
    for (const TraversalEntry& l : traversals) {
      if (l.mapping) continue;
      ExperimentJob job;  // the paper's reference: the radar ground truth aligned as the maps' poses are
      job.id = "gt_" + world + "_" + l.name;
      job.kind = JobKind::kScore;
      job.world = world;
      job.output = (wout / "gt" / (l.name + ".tum")).string();
      job.argv = {"align-gt", "--traversal", l.path, "--reference-traversal", traversals.front().path, "-o", job.output};
      job.localization_traversal = l.name;
      plan.jobs.push_back(job);
    }
  }
  int index = 0;
  for (std::size_t w = 0; w < worlds.size(); ++w) {
    const std::string world = world_name(worlds[w]);
    const std::vector<TraversalEntry>& traversals = traversals_of[w];
    for (const LocalizerProfile& profile : config.localizers) {
      for (const TraversalEntry& m : mapping_traversals(config, traversals)) {
        for (const std::string& type : config.map_types) {
          const std::string map = (out / world / "maps" / (m.name + "_" + type + ".h5")).string();
          for (const std::string& method : config.methods) {
            std::uint64_t k = 0;
            for (const TraversalEntry& l : traversals) {
              if (l.mapping) continue;
              char id[32];
              std::snprintf(id, sizeof id, "run_%03d", index);
              ExperimentJob job;
              job.id = id;
              job.kind = JobKind::kRun;
              job.world = world;
              job.localizer = profile.name;
              job.map_traversal = m.name;
              job.map_type = type;
              job.method = method;
              job.localization_traversal = l.name;
              job.days_between = std::abs(l.day - m.day);
              job.seed = config.seed + 1000u * k++;
              job.reference = (fs::path(l.path) / "truth" / "poses_velodyne.tum").string();
              job.reference_gt = (out / world / "gt" / (l.name + ".tum")).string();
              const fs::path dir = out / "runs" / job.id;
              job.output = (dir / "result.json").string();
              job.argv = threads({"localize", "--map", map, "--traversal", l.path, "--method", method, "--seed",
                                  std::to_string(job.seed), "-o", (dir / "estimate.tum").string()});
              // A profile's file holds its own particle count; `particles` is the default profile's.
              if (profile.config.empty()) job.argv.insert(job.argv.end(), {"--particles", std::to_string(config.particles)});
              else job.argv.insert(job.argv.end(), {"--config", profile.config});
              job.argv.insert(job.argv.end(), config.localize_args.begin(), config.localize_args.end());
              job.cpus = run_cpus;
              plan.jobs.push_back(job);
              ++index;
            }
          }
        }
      }
    }
  }
  return plan;
}

std::vector<std::string> experiment_rerun(const std::string& config_path, const std::vector<std::string>& data_overrides,
                                          const std::string& out_dir) {
  std::vector<std::string> rerun = {"experiment", "--config", config_path};
  for (const std::string& d : data_overrides) rerun.insert(rerun.end(), {"--data", d});
  rerun.insert(rerun.end(), {"--out", out_dir});
  return rerun;
}

std::vector<PlanStage> plan_stages(const ExperimentPlan& plan) {
  std::vector<PlanStage> stages = {{"prepare", {}, 1}, {"runs", {}, 1}, {"merge", {}, 1}};
  for (const ExperimentJob& job : plan.jobs) {
    PlanStage& s = stages[job.kind == JobKind::kMap || job.kind == JobKind::kScore ? 0 : job.kind == JobKind::kRun ? 1 : 2];
    s.jobs.push_back(&job);
    s.cpus = std::max(s.cpus, job.cpus);
  }
  std::vector<PlanStage> out;
  for (PlanStage& s : stages) {
    if (!s.jobs.empty()) out.push_back(std::move(s));
  }
  return out;
}

void write_plan_files(const ExperimentPlan& plan, const std::string& exe) {
  fs::create_directories(plan.out_dir);
  nlohmann::json j = nlohmann::json::array();
  for (const ExperimentJob& job : plan.jobs) {
    j.push_back({{"id", job.id}, {"kind", kind_name(job.kind)}, {"command", job.argv}, {"output", job.output},
                 {"world", job.world}, {"localizer", job.localizer}, {"seed", job.seed}, {"reference_gt", job.reference_gt},
                 {"map_traversal", job.map_traversal}, {"map_type", job.map_type}, {"method", job.method},
                 {"localization_traversal", job.localization_traversal}, {"days_between", job.days_between},
                 {"reference", job.reference}, {"cpus", job.cpus}});
  }
  write_text_atomically((fs::path(plan.out_dir) / "plan.json").string(), [&](std::ostream& o) { o << j.dump(2) << "\n"; });
  const std::vector<PlanStage> stages = plan_stages(plan);
  write_text_atomically((fs::path(plan.out_dir) / "plan.txt").string(), [&](std::ostream& o) {
    std::size_t line = 3 + stages.size() + (plan.report.empty() ? 0 : 1);  // the first job's line
    o << "# One job per line, in " << stages.size() << " stage(s): every line of a stage must finish before the next one starts\n"
      << "# (e.g. sed -n " << line << "," << line + (stages.empty() ? 0 : stages.front().jobs.size()) - 1
      << "p plan.txt | parallel -j4 for stage 1; --emit slurm|parallel DIR writes the scripts).\n";
    for (std::size_t s = 0; s < stages.size(); ++s) {
      o << "#   " << s + 1 << ". " << stages[s].name << ": " << stages[s].jobs.size() << " job(s), lines " << line << "-"
        << line + stages[s].jobs.size() - 1 << "\n";
      line += stages[s].jobs.size();
    }
    if (!plan.report.empty()) o << "# then: " << shell_words({exe}) << " " << shell_words(plan.report) << "\n";
    for (const PlanStage& stage : stages) {
      for (const ExperimentJob* job : stage.jobs) o << shell_words({exe}) << " " << shell_words(plan.rerun) << " --job " << job->id << "\n";
    }
  });
}

bool job_done(const ExperimentJob& job) {
  return fs::exists(job.output) && stored_fingerprint(job) == job_fingerprint(job);
}

}  // namespace steadymap
