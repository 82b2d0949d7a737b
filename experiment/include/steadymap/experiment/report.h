#pragma once
// The experiment's results: each finished run's result.json collected into results.csv, results.md
// (Table III layout, ATE by days, filter scores) and the figures (see plot.h).
#include <ostream>
#include <string>
#include <vector>

#include "steadymap/experiment/plan.h"

namespace steadymap {

/// Per-run result, as stored in runs/<id>/result.json.
struct RunResult {
  ExperimentJob job;
  double ate_rmse = 0, rpe_rmse = 0, ate_max = 0, convergence_time = 0, wall_time = 0;
  bool converged = false;
};

/// Reads the results of the finished runs (missing ones are listed in `missing`).
std::vector<RunResult> collect_results(const ExperimentPlan& plan, std::vector<std::string>* missing);

/// results.csv, results.md (Table III layout + filter scores) and the figures (via python3/matplotlib,
/// see make_figures: a missing plot script or interpreter is one line on `warnings`, the tables are
/// written all the same). Returns the Markdown table text.
std::string write_reports(const ExperimentPlan& plan, const std::vector<RunResult>& results, std::ostream& warnings);

}  // namespace steadymap
