#pragma once
// `--emit slurm|parallel DIR`: a plan's stages (plan_stages) as ready scripts for a cluster, so its
// users write no glue. Every task runs one job the way plan.txt does (`steadymap <rerun> --job ID`,
// from the folder the plan was made in), and the plan's report step runs
// last; a job whose result is fresh exits at once (its fingerprint), so running the scripts again
// resumes.
//
// DIR/<stage>.jobs       the job IDs of a stage, one per line (task i runs line i + 1)
// slurm:    DIR/<n>_<stage>.sbatch, one job array per stage (logs: DIR/logs/<stage>_<array job>_<task>.log),
//           DIR/<n>_report.sbatch, and DIR/submit.sh, which submits them in order, each stage
//           `--dependency=afterok` on the one before (a failed stage cancels the rest), throttled to
//           cluster.max_running tasks at once (%N, per array: a stage split at max_array_size into
//           k arrays runs up to k·N), with cluster.cpus / memory / time per task.
// parallel: DIR/run.sh, GNU parallel per stage with --joblog DIR/<stage>.joblog --resume-failed
//           (a stage stops the script when one of its jobs failed), then the report.
#include <string>

#include "steadymap/experiment/config.h"
#include "steadymap/experiment/plan.h"

namespace steadymap {

enum class ClusterEngine { kSlurm, kParallel };

/// "slurm" | "parallel"; InputError otherwise.
ClusterEngine parse_cluster_engine(const std::string& name);

/// Writes the scripts of `engine` for the plan into `dir` (created). `workdir` is the folder the
/// tasks run in (where the plan's relative paths hold); `steadymap_exe` what they run. Returns the
/// script to start (submit.sh or run.sh). Throws InputError when cluster.validate() fails.
std::string emit_cluster_scripts(const ExperimentPlan& plan, ClusterEngine engine, const ClusterRunConfig& cluster,
                                 const std::string& steadymap_exe, const std::string& dir, const std::string& workdir);

}  // namespace steadymap
