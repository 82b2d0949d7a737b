#include "steadymap/experiment/plan.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "steadymap/experiment/fingerprint.h"
#include "steadymap/experiment/plan_checks.h"
#include "steadymap/formats/util/atomic_file.h"
#include "steadymap/formats/util/output_guard.h"
#include "steadymap/formats/util/shell_words.h"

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

bool is_robotcar(const TraversalEntry& t) { return t.format == "robotcar"; }

/// A job's traversal: `--traversal DIR`, then --format (a KITTI/PCD source, or a format the index
/// names) and --poses (the index's TUM poses). A RobotCar traversal of `simulate`: `--traversal DIR`.
std::vector<std::string> source_args(const TraversalEntry& t) {
  std::vector<std::string> a = {"--traversal", t.path};
  if (t.format_given || !is_robotcar(t)) a.insert(a.end(), {"--format", t.format});
  if (!t.poses.empty()) a.insert(a.end(), {"--poses", t.poses});
  for (const auto& [option, topic] : {std::pair<const char*, const std::string&>{"--topic", t.cloud_topic}, {"--poses-topic", t.poses_topic},
                                      {"--odometry-topic", t.odometry_topic}}) {
    if (!topic.empty()) a.insert(a.end(), {option, topic});
  }
  return a;
}

/// A job of world `world` on traversal `t`, its command `command` + source_args(t) + `rest`.
ExperimentJob source_job(const std::string& id, JobKind kind, const std::string& world, const TraversalEntry& t, const std::string& command,
                         const std::vector<std::string>& rest) {
  ExperimentJob job;
  job.id = id;
  job.kind = kind;
  job.world = world;
  job.source_format = t.format;
  job.poses = t.poses;
  job.argv = {command};
  for (const std::vector<std::string>& part : {source_args(t), rest}) job.argv.insert(job.argv.end(), part.begin(), part.end());
  return job;
}

/// The maps, filter scores and ground truths of one world (out/<world>/maps, scores, gt).
void add_preparation(const ExperimentConfig& config, const std::string& world, const std::vector<TraversalEntry>& traversals,
                     const fs::path& out, ExperimentPlan* plan) {
  const fs::path wout = out / world;
  // RobotCar: every map in the world frame of the data set's first traversal (that of the truth,
  // eq. 3). KITTI, PCD: in their poses' frame, one for the data set (dataset_index.h).
  const TraversalEntry& first = traversals.front();
  const std::vector<std::string> world_from = is_robotcar(first) ? std::vector<std::string>{"--world-from", first.path} : std::vector<std::string>{};
  for (const TraversalEntry& m : mapping_traversals(config, traversals)) {
    for (const std::string& type : config.map_types) {
      const std::string map = (wout / "maps" / (m.name + "_" + type + ".h5")).string();
      std::vector<std::string> rest = world_from;
      rest.insert(rest.end(), {"--map-type", type, "-o", map});
      if (config.threads_per_job > 0) rest.insert(rest.end(), {"--threads", std::to_string(config.threads_per_job)});
      rest.insert(rest.end(), config.build_args.begin(), config.build_args.end());
      ExperimentJob job = source_job("map_" + world + "_" + m.name + "_" + type, JobKind::kMap, world, m, "build", rest);
      job.output = map;
      // A build reads scans on a thread of its own beside its ray-traversal threads (2 by default,
      // which share a core with the map's own work): two cores by default, one more per extra thread.
      job.cpus = 1 + std::max(1, config.threads_per_job);
      plan->jobs.push_back(job);
    }
  }
  for (const TraversalEntry& l : traversals) {
    if (l.mapping || l.truth.empty()) continue;  // partition-score needs the simulator's truth
    ExperimentJob job;
    job.id = "score_" + world + "_" + l.name;
    job.kind = JobKind::kScore;
    job.world = world;
    job.source_format = l.format;
    job.output = (wout / "scores" / (l.name + ".json")).string();
    job.argv = {"partition-score", "--traversal", l.path, "--json"};
    job.stdout_is_output = true;
    job.localization_traversal = l.name;
    plan->jobs.push_back(job);
  }
  for (const TraversalEntry& l : traversals) {
    if (l.mapping) continue;
    // The paper's reference: the radar ground truth aligned as the maps' poses are; a KITTI or PCD
    // traversal's: its own poses at the scan stamps, in the frame its maps are built in.
    const std::string gt = (wout / "gt" / (l.name + ".tum")).string();
    std::vector<std::string> rest = is_robotcar(l) ? std::vector<std::string>{"--reference-traversal", first.path} : std::vector<std::string>{};
    rest.insert(rest.end(), {"-o", gt});
    ExperimentJob job = source_job("gt_" + world + "_" + l.name, JobKind::kScore, world, l, "align-gt", rest);
    job.output = gt;
    job.localization_traversal = l.name;
    plan->jobs.push_back(job);
  }
}

/// The localisation run of traversal `l` in `map`: the job's fields and command but id and output.
ExperimentJob localisation_job(const ExperimentConfig& config, const LocalizerProfile& profile, const std::string& map, const TraversalEntry& l,
                               const std::string& method, std::uint64_t seed, const fs::path& dir) {
  std::vector<std::string> rest;
  if (!l.odometry.empty()) rest = {"--odometry", l.odometry};
  else if (!is_robotcar(l)) rest = {"--odometry-seed", std::to_string(seed)};  // the derived odometry's noise: the run's seed
  rest.insert(rest.end(), {"--method", method, "--seed", std::to_string(seed), "-o", (dir / "estimate.tum").string()});
  if (config.threads_per_job > 0) rest.insert(rest.end(), {"--threads", std::to_string(config.threads_per_job)});
  // A profile's file holds its own particle count; `particles` is the default profile's.
  if (profile.config.empty()) rest.insert(rest.end(), {"--particles", std::to_string(config.particles)});
  else rest.insert(rest.end(), {"--config", profile.config});
  rest.insert(rest.end(), config.localize_args.begin(), config.localize_args.end());
  ExperimentJob job = source_job("", JobKind::kRun, "", l, "localize", rest);
  job.argv.insert(job.argv.begin() + 1, {"--map", map});
  job.odometry = l.odometry;
  job.localizer = profile.name;
  job.method = method;
  job.localization_traversal = l.name;
  job.seed = seed;
  job.output = (dir / "result.json").string();
  job.cpus = config.threads_per_job > 0 ? config.threads_per_job : 2;  // localize scores on 2 threads by default, beside its scan preparation
  return job;
}

}  // namespace

/// The experiment writes into out/ and out/<world>/: neither may be a data set folder, nor lie inside
/// a traversal folder it reads (the one output guard, output_guard.h).
void refuse_outputs_over_data(const std::string& out_dir, const std::vector<std::string>& worlds,
                              const std::vector<std::vector<TraversalEntry>>& traversals_of) {
  CommandInputs data;
  data.files = worlds;  // a data set folder as a whole: the output may not be it
  for (const std::vector<TraversalEntry>& traversals : traversals_of) {
    for (const TraversalEntry& t : traversals) data.folders.push_back(t.path);
  }
  refuse_output_over_inputs(out_dir, "--out", data);
  for (const std::string& world : worlds) {
    refuse_output_over_inputs((fs::path(out_dir) / world_name(world)).string(), "--out (its folder of " + world_name(world) + ")", data);
  }
}

ExperimentPlan make_plan(const ExperimentConfig& config, const std::string& out_dir) {
  ExperimentPlan plan;
  plan.out_dir = out_dir;
  const fs::path out(out_dir);
  const std::vector<std::string> worlds = world_dirs(config);
  std::vector<std::vector<TraversalEntry>> traversals_of;
  for (const std::string& dir : worlds) traversals_of.push_back(read_dataset_index(dir));
  refuse_outputs_over_data(out_dir, worlds, traversals_of);
  for (std::size_t w = 0; w < worlds.size(); ++w) {
    if (!traversals_of[w].empty()) add_preparation(config, world_name(worlds[w]), traversals_of[w], out, &plan);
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
              std::snprintf(id, sizeof id, "run_%03d", index++);
              ExperimentJob job = localisation_job(config, profile, map, l, method, config.seed + 1000u * k++, out / "runs" / id);
              job.id = id;
              job.world = world;
              job.map_traversal = m.name;
              job.map_type = type;
              job.days_between = std::abs(l.day - m.day);
              job.reference_gt = (out / world / "gt" / (l.name + ".tum")).string();
              job.reference = l.truth.empty() ? job.reference_gt : l.truth;
              plan.jobs.push_back(job);
            }
          }
        }
      }
    }
  }
  for (ExperimentJob& job : plan.jobs) job.plan_dir = plan.out_dir, job.plan_has_reports = true;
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
  refuse_runs_the_localizer_rejects(plan, exe);
  fs::create_directories(plan.out_dir);
  nlohmann::json j = nlohmann::json::array();
  for (const ExperimentJob& job : plan.jobs) {
    j.push_back({{"id", job.id}, {"kind", kind_name(job.kind)}, {"command", job.argv}, {"output", job.output},
                 {"world", job.world}, {"localizer", job.localizer}, {"seed", job.seed}, {"reference_gt", job.reference_gt},
                 {"map_traversal", job.map_traversal}, {"map_type", job.map_type}, {"method", job.method},
                 {"localization_traversal", job.localization_traversal}, {"days_between", job.days_between},
                 {"reference", job.reference}, {"cpus", job.cpus}, {"source_format", job.source_format}, {"poses", job.poses},
                 {"odometry", job.odometry}});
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
