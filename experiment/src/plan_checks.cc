#include "steadymap/experiment/plan_checks.h"

#include <filesystem>
#include <set>

#include "steadymap/experiment/dataset_index.h"
#include "steadymap/formats/error.h"

namespace steadymap {
namespace fs = std::filesystem;

namespace {

void refuse_empty_or_twice(const std::vector<std::string>& values, const char* key) {
  if (values.empty()) throw InputError(std::string("experiment: ") + key + " is empty: the plan would have no runs");
  std::set<std::string> seen;
  for (const std::string& v : values)
    if (!seen.insert(v).second) throw InputError(std::string("experiment: ") + key + " lists '" + v + "' twice");
}

}  // namespace

void refuse_degenerate_plan(const ExperimentConfig& config, const ExperimentPlan& plan) {
  refuse_empty_or_twice(config.map_types, "map_types");
  refuse_empty_or_twice(config.methods, "methods");
  for (const std::string& data_dir : world_dirs(config)) {
    const std::string index = (fs::path(data_dir) / "preset.json").string();
    const std::vector<TraversalEntry> traversals = read_dataset_index(data_dir);
    if (traversals.empty()) throw InputError(located(index, "traversals", "the list is empty: nothing to map or localise"));
    std::set<std::string> names;
    int mapping = 0;
    for (const TraversalEntry& t : traversals) {
      if (!names.insert(t.name).second) throw InputError(located(index, "traversals", "'" + t.name + "' is listed twice"));
      mapping += t.mapping;
    }
    if (mapping == 0) throw InputError(located(index, "traversals", "no mapping traversal (\"mapping\": true): no map to localise in"));
    if (mapping == static_cast<int>(traversals.size()))
      throw InputError(located(index, "traversals", "every traversal is a mapping traversal: nothing to localise"));
  }
  std::set<std::string> ids, outputs;
  for (const ExperimentJob& job : plan.jobs) {
    if (!ids.insert(job.id).second) throw InputError("experiment: two jobs with the id '" + job.id + "'");
    if (!outputs.insert(job.output).second) throw InputError("experiment: two jobs write " + job.output);
  }
}

}  // namespace steadymap
