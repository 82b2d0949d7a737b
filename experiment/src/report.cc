#include "steadymap/experiment/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "steadymap/experiment/plot.h"
#include "steadymap/experiment/statistics.h"
#include "steadymap/formats/util/atomic_file.h"
#include "steadymap/formats/core/error.h"
#include "decimal.h"

namespace steadymap {
namespace fs = std::filesystem;

namespace {

std::string table_iii(const std::vector<RunResult>& results) {
  std::vector<std::string> methods, map_types;
  std::map<std::pair<std::string, std::string>, std::vector<const RunResult*>> cells;
  for (const RunResult& r : results) {
    if (std::find(methods.begin(), methods.end(), r.job.method) == methods.end()) methods.push_back(r.job.method);
    if (std::find(map_types.begin(), map_types.end(), r.job.map_type) == map_types.end()) map_types.push_back(r.job.map_type);
    cells[{r.job.method, r.job.map_type}].push_back(&r);
  }
  std::ostringstream md;
  md << "| method |";
  for (const auto& t : map_types) md << " ATE mean (" << t << " map) | ATE var | RPE mean | RPE var | converged |";
  md << "\n|---|";
  for (std::size_t i = 0; i < map_types.size(); ++i) md << "---|---|---|---|---|";
  md << "\n";
  for (const std::string& m : methods) {
    md << "| " << m << " |";
    for (const std::string& t : map_types) {
      std::vector<double> ate, rpe;
      int converged = 0;
      for (const RunResult* r : cells[{m, t}]) ate.push_back(r->ate_rmse), rpe.push_back(r->rpe_rmse), converged += r->converged;
      const SampleSummary a = summarize(ate), p = summarize(rpe);
      md << " " << fixed4(a.mean) << " | " << fixed4(a.variance) << " | " << fixed4(p.mean) << " | " << fixed4(p.variance) << " | "
         << converged << "/" << ate.size() << " |";
    }
    md << "\n";
  }
  return md.str();
}

std::string ate_by_days(const std::vector<RunResult>& results) {
  std::map<std::string, std::map<int, std::vector<double>>> by;
  std::map<int, int> days;
  for (const RunResult& r : results) {
    by[r.job.map_type + " map / " + r.job.method][r.job.days_between].push_back(r.ate_rmse);
    days[r.job.days_between] = 1;
  }
  std::ostringstream md;
  md << "| map / method |";
  for (const auto& [d, _] : days) md << " " << d << " d |";
  md << "\n|---|";
  for (std::size_t i = 0; i < days.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& [name, row] : by) {
    md << "| " << name << " |";
    for (const auto& [d, _] : days) {
      auto it = row.find(d);
      md << " " << (it == row.end() ? std::string("–") : fixed4(summarize(it->second).mean)) << " |";
    }
    md << "\n";
  }
  return md.str();
}

/// The runs of each localiser profile, profiles in the order of their first run.
std::vector<std::pair<std::string, std::vector<RunResult>>> by_profile(const std::vector<RunResult>& results) {
  std::vector<std::pair<std::string, std::vector<RunResult>>> out;
  for (const RunResult& r : results) {
    auto it = std::find_if(out.begin(), out.end(), [&](const auto& p) { return p.first == r.job.localizer; });
    if (it == out.end()) it = out.insert(out.end(), {r.job.localizer, {}});
    it->second.push_back(r);
  }
  return out;
}

bool is_partition_score(const ExperimentJob& job) {
  // kScore jobs are also the ground-truth alignments (align-gt, a TUM file): only partition-score's.
  return job.kind == JobKind::kScore && !job.argv.empty() && job.argv[0] == "partition-score";
}

/// Whether the plan scores the partition on world/traversal (only traversals with simulator truth).
bool has_partition_score(const ExperimentPlan& plan, const std::string& world, const std::string& traversal) {
  return std::any_of(plan.jobs.begin(), plan.jobs.end(), [&](const ExperimentJob& job) {
    return is_partition_score(job) && job.world == world && job.localization_traversal == traversal;
  });
}

std::string filter_scores(const ExperimentPlan& plan) {
  std::ostringstream md;
  md << "| world | localisation traversal | dynamic filter SA | DA | AA | semantic filter semi-static recall |\n"
     << "|---|---|---|---|---|---|\n";
  for (const ExperimentJob& job : plan.jobs) {
    if (!is_partition_score(job) || !job_done(job)) continue;
    std::ifstream in(job.output);
    nlohmann::json j;
    try {
      in >> j;
    } catch (const nlohmann::json::exception& e) {
      throw InputError(located(job.output, "", std::string("not valid JSON: ") + e.what()));
    }
    auto num = [&](const char* k) { return j.contains(k) && j[k].is_number() ? fixed4(j[k].get<double>()) : std::string("–"); };
    md << "| " << job.world << " | " << job.localization_traversal << " | " << num("SA") << " | " << num("DA") << " | " << num("AA") << " | "
       << num("semi_static_recall") << " |\n";
  }
  // A traversal without the simulator's truth (KITTI, PCD, a real drive) has its ground truth only.
  for (const ExperimentJob& job : plan.jobs) {
    if (job.kind != JobKind::kScore || is_partition_score(job) || has_partition_score(plan, job.world, job.localization_traversal)) continue;
    md << "| " << job.world << " | " << job.localization_traversal << " | not available (no truth) | – | – | – |\n";
  }
  return md.str();
}

/// The worlds whose runs are scored against their ground truth in place of the simulator's truth.
std::string references_without_truth(const std::vector<RunResult>& results) {
  std::vector<std::string> worlds;
  for (const RunResult& r : results) {
    if (r.job.reference == r.job.reference_gt && std::find(worlds.begin(), worlds.end(), r.job.world) == worlds.end()) worlds.push_back(r.job.world);
  }
  if (worlds.empty()) return "";
  std::string out = "Without the simulator's truth (KITTI, PCD, real drives) the truth columns are the ground truth (ate_truth = ate_gt: ";
  out += "the source's own poses, or the aligned radar ground truth of a RobotCar drive) in ";
  for (std::size_t i = 0; i < worlds.size(); ++i) out += (i ? ", " : "") + worlds[i];
  return out + ".\n\n";
}

/// The reports, each with the name retire_reports gives it.
struct ReportFile {
  const char* name;
  const char* stale_name;
};
constexpr ReportFile kReportTables[] = {
    {"results.csv", "results.stale.csv"}, {"results.md", "results.stale.md"}, {"cells.csv", "cells.stale.csv"}};

/// The figures of plot_experiment.py: fig3_<profile>.png, fig3_boxplot.png, ate_vs_days.png.
bool is_figure(const std::string& name) {
  const bool png = name.size() > 4 && name.compare(name.size() - 4, 4, ".png") == 0;
  return png && (name.rfind("fig3_", 0) == 0 || name == "ate_vs_days.png");
}

/// The ids of the plan's runs that have no result among `results`.
std::vector<std::string> runs_without_result(const ExperimentPlan& plan, const std::vector<RunResult>& results) {
  std::vector<std::string> missing;
  for (const ExperimentJob& job : plan.jobs) {
    if (job.kind != JobKind::kRun) continue;
    const bool has = std::any_of(results.begin(), results.end(), [&](const RunResult& r) { return r.job.id == job.id; });
    if (!has) missing.push_back(job.id);
  }
  return missing;
}

/// The first lines of an incomplete results.md: how many runs lack a result, and which.
std::string incomplete_note(const std::vector<std::string>& missing, std::size_t results) {
  constexpr std::size_t kListed = 20;
  std::string ids;
  for (std::size_t i = 0; i < missing.size() && i < kListed; ++i) ids += (i ? ", " : "") + missing[i];
  if (missing.size() > kListed) ids += ", and " + std::to_string(missing.size() - kListed) + " more";
  return "**Incomplete**: " + std::to_string(missing.size()) + " of " + std::to_string(missing.size() + results) +
         " runs have no current result (not run yet, failed, or stale): " + ids +
         ". Every table below covers the other runs only; run the experiment again to complete them.\n\n";
}

}  // namespace

void retire_reports(const std::string& out_dir) {
  // Jobs running at once all set the reports aside: a file another one moved first is no error.
  auto refuse_unless_gone = [](const std::error_code& ec, const fs::path& path, const char* what) {
    if (ec && ec != std::errc::no_such_file_or_directory)
      throw InputError(located(path.string(), "", std::string("cannot ") + what + " the report made from the results so far: " + ec.message()));
  };
  std::error_code ec;
  for (const ReportFile& f : kReportTables) {
    const fs::path current = fs::path(out_dir) / f.name;
    if (!fs::is_regular_file(current, ec)) continue;
    fs::rename(current, fs::path(out_dir) / f.stale_name, ec);
    refuse_unless_gone(ec, current, "set aside");
  }
  if (!fs::is_directory(out_dir, ec)) return;
  for (const fs::directory_entry& e : fs::directory_iterator(out_dir, ec)) {
    if (!is_figure(e.path().filename().string()) || !e.is_regular_file(ec)) continue;
    fs::remove(e.path(), ec);
    refuse_unless_gone(ec, e.path(), "remove");
  }
}

std::vector<RunResult> collect_results(const ExperimentPlan& plan, std::vector<std::string>* missing) {
  std::vector<RunResult> out;
  for (const ExperimentJob& job : plan.jobs) {
    if (job.kind != JobKind::kRun) continue;
    if (!job_done(job)) {
      if (missing) missing->push_back(job.id);
      continue;
    }
    std::ifstream in(job.output);
    nlohmann::json j;
    try {
      in >> j;
      RunResult r;
      r.job = job;
      r.ate_rmse = j.at("ate_rmse").get<double>();
      r.ate_gt = j.at("ate_gt").get<double>();  // no default: a missing reference is not 0 m
      r.rpe_rmse = j.at("rpe_rmse").get<double>();
      r.ate_max = j.at("ate_max").get<double>();
      r.converged = j.at("converged").get<bool>();
      r.convergence_time = j.at("convergence_time").get<double>();
      // Not converged, or a result from before the field: no tracking phase to score.
      r.ate_after_convergence = r.converged && j.contains("ate_rmse_converged") ? j.at("ate_rmse_converged").get<double>()
                                                                                : std::numeric_limits<double>::quiet_NaN();
      r.wall_time = j.at("wall_time").get<double>();
      out.push_back(r);
    } catch (const nlohmann::json::exception& e) {
      throw InputError(located(job.output, "", std::string("expected a run result: ") + e.what()));
    }
  }
  return out;
}

std::string write_reports(const ExperimentPlan& plan, const std::vector<RunResult>& results, std::ostream& warnings) {
  const fs::path out(plan.out_dir);
  const std::string csv_path = (out / "results.csv").string();
  write_results_csv(csv_path, results);
  write_cells_csv((out / "cells.csv").string(), results);
  const std::vector<std::string> missing = runs_without_result(plan, results);
  std::ostringstream md;
  md << "# Experiment results\n\n" << (missing.empty() ? "" : incomplete_note(missing, results.size())) << results.size()
     << " runs. ATE / RPE RMSE in metres, variance across runs (n − 1).\n\n" << references_without_truth(results);
  if (results.empty()) md << "Tables III and the findings: not available (no run has finished).\n\n";
  md << "## Table III and the paper's findings, per localiser profile and reference\n\n" << statistics_report(results)
     << "## Table III layout, per localiser profile (every run, against the truth)\n\n";
  for (const auto& [profile, runs] : by_profile(results)) md << "### Profile `" << profile << "`\n\n" << table_iii(runs) << "\n";
  md << "## Mean ATE by days between mapping and localisation, per localiser profile\n\n";
  for (const auto& [profile, runs] : by_profile(results)) md << "### Profile `" << profile << "`\n\n" << ate_by_days(runs) << "\n";
  md << "## Filters against the simulator's truth\n\n" << filter_scores(plan)
     << "\nFigures: `fig3_<profile>.png` per localiser profile (ATE against the truth per method and map type, the 95 % "
        "CI of each mean marked), `fig3_boxplot.png` (the first profile's), `ate_vs_days.png`.\n";
  const std::string text = md.str();
  write_text_atomically((out / "results.md").string(), [&](std::ostream& o) { o << text; });
  if (missing.empty()) {
    for (const ReportFile& f : kReportTables) fs::remove(out / f.stale_name);
  }
  if (!results.empty()) make_figures(plot_tools_from_environment(), csv_path, out.string(), warnings);
  return text;
}

}  // namespace steadymap
