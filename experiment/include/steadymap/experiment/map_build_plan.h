#pragma once
// A city-scale build as a plan (`steadymap build --plan-only` over several traversals): one map job
// per traversal, all in the world frame of one reference traversal, then the merge of their maps
// (`steadymap merge`, pipeline/map_merge.h) into the output. The jobs run wherever the experiment's
// do (--job ID, --jobs N here, --emit slurm|parallel DIR), resume through the same fingerprints,
// and the merged map is the exact merge of the per-traversal maps: what differs from one build of
// all traversals is in docs/CONVENTIONS.md §3.
#include <string>
#include <vector>

#include "steadymap/experiment/plan.h"

namespace steadymap {

struct MapBuildRequest {
  std::vector<std::string> traversals;  ///< Traversal folders, merged in this order.
  std::string world_from;               ///< Traversal that defines the world frame; empty: the first.
  std::vector<std::string> build_args;  ///< Further `steadymap build` arguments for every traversal (map type, poses, config, ...).
  std::string output;                   ///< The merged map (.h5).
  std::string plan_dir;                 ///< plan.json, plan.txt and maps/<ii>_<traversal>.h5; empty: "<output>.plan".
  int threads = 0;                      ///< The builds' --threads (0: the build's default, 1).
};

/// The plan: jobs map_<ii>_<traversal name> (kMap, one per traversal, ii its position) and merge
/// (kMerge). plan.out_dir is the plan folder; rerun and report are left to the caller. Throws
/// InputError without traversals, with one given twice, or without an output.
ExperimentPlan make_map_build_plan(const MapBuildRequest& request);

}  // namespace steadymap
