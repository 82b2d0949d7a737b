#pragma once
// Plans that cannot run are refused before anything is written or run: the matrix must have at least
// one map type, method, mapping traversal and localisation traversal, no entry twice, and every
// traversal's folder must exist; threads_per_job and particles must lie in their ranges; and the
// localize command must accept the command lines of the runs. The reason is an InputError (exit
// status 2).
#include <string>

#include "steadymap/experiment/config.h"
#include "steadymap/experiment/plan.h"

namespace steadymap {

/// Throws InputError naming the first reason the plan of `config` cannot run; `plan` is make_plan's.
void refuse_degenerate_plan(const ExperimentConfig& config, const ExperimentPlan& plan);

/// Throws InputError when `steadymap_exe` refuses the command line of one of the plan's localisation
/// runs, so that localize_args (and a profile's config file) fail at plan time, not in every run.
/// The localize command itself parses each distinct shape of the runs' command lines (a profile and
/// its option names): `steadymap <run's command> --print-config`, which applies the command's own
/// rules (value ranges, options given twice, the config file's keys) and stops before reading any
/// input. The message names localize_args and the profile, then gives the command's own reason.
void refuse_runs_the_localizer_rejects(const ExperimentPlan& plan, const std::string& steadymap_exe);

}  // namespace steadymap
