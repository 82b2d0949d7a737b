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
  double ate_rmse = 0;  ///< Against the simulator's truth (ate_truth) [m].
  double ate_gt = 0;    ///< Against the aligned radar ground truth (the paper's reference) [m].
  double rpe_rmse = 0, ate_max = 0, convergence_time = 0, wall_time = 0;
  /// ATE against the truth from the convergence time on [m] (the tracking phase); NaN when the run
  /// did not converge or its result predates the field.
  double ate_after_convergence = 0;
  bool converged = false;
};

/// results.csv: one row per run, the columns (world, localizer, map_traversal,
/// map_type, method, loc_traversal, days, seed, ate_truth, ate_gt, rpe, converged, convergence_s,
/// estimate relative to the output folder) and run, ate_max, wall_time.
void write_results_csv(const std::string& path, const std::vector<RunResult>& results);
/// cells.csv: per profile, reference (truth, gt), map type and method the n, mean, variance and
/// the 95 % bootstrap CI of Table III (what the plot script marks on Fig. 3).
void write_cells_csv(const std::string& path, const std::vector<RunResult>& results);
/// results.md's statistics, per localiser profile and reference (truth, gt; runs of which none has
/// the simulator's truth, KITTI/PCD ones, have the one, gt): Table III (mean, variance, 95 %
/// bootstrap CI per cell) and the paired differences of the paper's three findings (CI, sign test;
/// "not available" when no two runs pair). Pairs: same world, map traversal, localisation traversal and seed.
/// With the truth also after convergence: the tracking phase's ATE of the converged runs, beside
/// the convergence rate and time per cell, and the findings over the pairs where both runs converged.
std::string statistics_report(const std::vector<RunResult>& results);

/// Reads the results of the finished runs (missing ones are listed in `missing`).
std::vector<RunResult> collect_results(const ExperimentPlan& plan, std::vector<std::string>* missing);

/// results.csv, results.md (Table III layout + filter scores, "not available (no truth)" for the
/// localisation traversals without the simulator's truth) and the figures (via python3/matplotlib,
/// see make_figures: a missing plot script or interpreter is one line on `warnings`, the tables are
/// written all the same). Returns the Markdown table text. When some of the plan's runs have no
/// result, results.md says so first, naming them; when none is missing, the copies retire_reports
/// set aside are removed.
std::string write_reports(const ExperimentPlan& plan, const std::vector<RunResult>& results, std::ostream& warnings);

/// Sets the reports of the plan folder `out_dir` aside before a job runs, so that a run that fails or
/// is interrupted leaves none that look current: results.csv, results.md and cells.csv are renamed
/// results.stale.csv, results.stale.md and cells.stale.csv, and the figures made from them
/// (fig3_*.png, ate_vs_days.png) are removed. Reports that are not there are left alone (a copy set
/// aside before stays). write_reports writes them again.
void retire_reports(const std::string& out_dir);

}  // namespace steadymap
