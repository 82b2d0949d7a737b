#pragma once
// Plans that cannot run are refused (issue 24): before anything is written or run, the matrix must have
// at least one map type, method, mapping traversal and localisation traversal, no entry twice, and every
// traversal's folder must exist; threads_per_job and particles must lie in their ranges. The reason is
// an InputError (exit status 2).
#include "steadymap/experiment/config.h"
#include "steadymap/experiment/plan.h"

namespace steadymap {

/// Throws InputError naming the first reason the plan of `config` cannot run; `plan` is make_plan's.
void refuse_degenerate_plan(const ExperimentConfig& config, const ExperimentPlan& plan);

}  // namespace steadymap
