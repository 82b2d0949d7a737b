// The city-scale build plan: a map job per traversal and their merge (map_build_plan.h).
#include "steadymap/experiment/map_build_plan.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>

#include "steadymap/formats/core/error.h"

namespace steadymap {
namespace fs = std::filesystem;

namespace {

/// The folder `p` names, without "." parts or a trailing separator ("data/c/" is data/c).
fs::path folder(const fs::path& p) {
  fs::path normal = p.lexically_normal();
  return normal.filename().empty() ? normal.parent_path() : normal;
}

}  // namespace

ExperimentPlan make_map_build_plan(const MapBuildRequest& r) {
  if (r.traversals.empty()) throw InputError("build: expected at least one --traversal");
  if (r.output.empty()) throw InputError("build: expected an output archive (-o MAP.h5)");
  std::set<fs::path> seen;
  for (const std::string& t : r.traversals) {
    if (!seen.insert(folder(fs::absolute(t))).second) throw InputError("build: --traversal " + t + " is given twice");
  }
  ExperimentPlan plan;
  plan.out_dir = r.plan_dir.empty() ? r.output + ".plan" : r.plan_dir;
  const std::string world = r.world_from.empty() ? r.traversals.front() : r.world_from;
  ExperimentJob merge;
  merge.id = "merge";
  merge.kind = JobKind::kMerge;
  merge.output = r.output;
  merge.argv = {"merge"};
  for (std::size_t i = 0; i < r.traversals.size(); ++i) {
    const std::string name = folder(r.traversals[i]).filename().string();
    char index[24];
    std::snprintf(index, sizeof index, "%02zu", i);
    ExperimentJob job;
    job.id = "map_" + std::string(index) + "_" + name;
    job.kind = JobKind::kMap;
    job.map_traversal = name;
    job.output = (fs::path(plan.out_dir) / "maps" / (std::string(index) + "_" + name + ".h5")).string();
    job.argv = {"build", "--traversal", r.traversals[i], "--world-from", world};
    if (r.threads > 0) job.argv.insert(job.argv.end(), {"--threads", std::to_string(r.threads)});
    job.argv.insert(job.argv.end(), r.build_args.begin(), r.build_args.end());
    job.argv.insert(job.argv.end(), {"-o", job.output, "-q"});
    job.cpus = 1 + std::max(1, r.threads);  // the build's reading thread beside its traversal threads
    merge.argv.push_back(job.output);
    plan.jobs.push_back(job);
  }
  merge.argv.insert(merge.argv.end(), {"-o", r.output});
  plan.jobs.push_back(merge);
  for (ExperimentJob& job : plan.jobs) job.plan_dir = plan.out_dir;
  return plan;
}

}  // namespace steadymap
