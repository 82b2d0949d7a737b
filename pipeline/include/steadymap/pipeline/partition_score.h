#pragma once
// Scores the partition f_d of a simulated traversal against its truth
// (<traversal>/truth/velodyne_left/<stamp>.truth: per point uint8 true class, uint16 true id),
// point by point, as the dynamic-point removal benchmarks do (CONVENTIONS §5):
//   dynamic filter:  SA = static points kept / static points (truth S and E both count as static),
//                    DA = dynamic points removed / dynamic points, AA = √(SA·DA);
//   semantic filter: recall of semi-static points (truth E not labelled static, i.e. kept out of
//                    a static map), the share of truth-static points it keeps, and the precision
//                    of its static class (truth S among the points labelled static);
//   combined (δ = {S} after both filters): truth-static points kept, non-static points removed.
#include <cstdint>
#include <string>
#include <vector>

#include "steadymap/pipeline/map_build.h"

namespace steadymap {

struct PartitionScoreOptions {
  std::string traversal;
  PoseSource poses = PoseSource::kGroundTruth;
  std::string extrinsics_dir;
  MapperConfig config;       ///< The dynamic filter is always run; partition.* and the label table apply.
  LabelSelection labels;     ///< --labels: the traversal's (network-like) labels by default, or auto, or a folder.
  std::uint64_t max_scans = 0;  ///< 0 = all
};

/// Where the dynamic filter kept truth-dynamic points (each point in the first that applies) and
/// why it removed static ones (truth S or E).
struct PartitionMisses {
  std::uint64_t no_ground_estimate = 0;    ///< Beyond ground.max_range.
  std::uint64_t beyond_cluster_range = 0;  ///< Beyond cluster.max_range.
  std::uint64_t ground = 0;                ///< Classed ground and in no cluster.
  std::uint64_t unclustered = 0;           ///< Above the ground in no cluster (too small, too high or too long).
  std::uint64_t not_movable = 0;           ///< In a cluster its labels call not movable.
  std::uint64_t not_moving = 0;            ///< In a movable cluster whose track is not moving.
  std::uint64_t static_removed_false_track = 0;     ///< In a moving cluster without truth-dynamic points.
  std::uint64_t static_removed_beside_dynamic = 0;  ///< In a moving cluster with truth-dynamic points.
};

struct PartitionScore {
  std::uint64_t scans = 0, points = 0;
  std::uint64_t truth_static = 0, truth_semi_static = 0, truth_dynamic = 0;
  // Dynamic filter.
  std::uint64_t static_kept = 0;       ///< Truth S or E not found moving.
  std::uint64_t dynamic_removed = 0;   ///< Truth D found moving.
  double SA = 0, DA = 0, AA = 0;
  // Semantic filter.
  std::uint64_t semi_static_removed = 0;  ///< Truth E with a non-static label.
  std::uint64_t static_labelled_static = 0;
  std::uint64_t labelled_static = 0;      ///< Points with a static label (any truth).
  double semi_static_recall = 0, static_kept_by_semantic = 0;
  double static_label_precision = 0;      ///< static_labelled_static / labelled_static.
  // Combined.
  std::uint64_t combined_static_kept = 0, combined_nonstatic_removed = 0;
  double combined_static_kept_rate = 0, combined_nonstatic_removed_rate = 0;
  PartitionMisses misses;
  // Time of the dynamic filter per scan [ms].
  double partition_ms_mean = 0, partition_ms_max = 0;
  std::string poses_used;
  std::string labels_used;
};

/// The build options that read a scored traversal as the build does, demanding a label per scan.
BuildOptions scoring_build_options(const PartitionScoreOptions& options);

/// Throws InputError when the traversal has no labels (--labels none, or an incomplete folder) or no
/// truth files.
PartitionScore score_partition(const PartitionScoreOptions& options);
std::string partition_score_to_text(const PartitionScore& score);
std::string partition_score_to_json(const PartitionScore& score);

}  // namespace steadymap
