#include "steadymap/experiment/plan_checks.h"

#include <cctype>
#include <filesystem>
#include <set>
#include <sstream>

#include "steadymap/experiment/dataset_index.h"
#include "steadymap/experiment/process.h"
#include "steadymap/formats/core/error.h"

namespace steadymap {
namespace fs = std::filesystem;

namespace {

void refuse_empty_or_twice(const std::vector<std::string>& values, const char* key) {
  if (values.empty()) throw InputError(std::string("experiment: ") + key + " is empty: the plan would have no runs");
  std::set<std::string> seen;
  for (const std::string& v : values)
    if (!seen.insert(v).second) throw InputError(std::string("experiment: ") + key + " lists '" + v + "' twice");
}

/// What makes two runs' command lines parse alike: the profile and the option names, in order.
std::string command_shape(const ExperimentJob& run) {
  std::string shape = run.localizer;
  for (const std::string& word : run.argv) {
    const bool option = word.size() > 1 && word[0] == '-' && !std::isdigit(static_cast<unsigned char>(word[1])) && word[1] != '.';
    if (option) shape += " " + word;
  }
  return shape;
}

/// The reason in a steadymap error output: its first "steadymap: [usage ]error: " line, without
/// that prefix; else its first line.
std::string reason_in(const std::string& output) {
  std::istringstream lines(output);
  std::string first;
  for (std::string line; std::getline(lines, line);) {
    if (first.empty()) first = line;
    for (const char* prefix : {"steadymap: error: ", "steadymap: usage error: "}) {
      if (line.rfind(prefix, 0) == 0) return line.substr(std::string(prefix).size());
    }
  }
  return first.empty() ? "(no message)" : first;
}

}  // namespace

void refuse_runs_the_localizer_rejects(const ExperimentPlan& plan, const std::string& exe) {
  std::set<std::string> checked;
  for (const ExperimentJob& job : plan.jobs) {
    if (job.kind != JobKind::kRun || !checked.insert(command_shape(job)).second) continue;
    std::vector<std::string> args = job.argv;
    args.push_back("--print-config");
    std::string output;
    const int status = spawn_and_capture(exe, args, &output);
    if (status == 127) throw InputError("experiment: cannot run " + exe + " to check the runs' command lines");
    if (status != 0) {
      throw InputError("experiment: localize_args and profile '" + job.localizer + "': `steadymap localize` refuses the runs' command line (" +
                       job.id + "): " + reason_in(output).substr(0, 400));
    }
  }
}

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
