#pragma once
// The build's scan preparation: turns scan k of a build plan into a MapScan — read, labels (files or
// the auto labeller, labels.h), partition f_d, deskew. Calls must come in increasing scan order (the
// dynamic filter keeps tracks).
#include <memory>
#include <vector>

#include "steadymap/converters/sweep.h"
#include "steadymap/ndt_om/ndt_om_builder.h"
#include "steadymap/partition/partition.h"
#include "steadymap/pipeline/build_plan.h"
#include "steadymap/pipeline/labels.h"

namespace steadymap::build {

struct TrackerSnapshot {
  std::size_t traversal = 0;
  std::vector<Track> tracks;
  std::uint64_t next_id = 1;
  Timestamp last_stamp = 0;
  bool motion_labels_seen = false;
};

struct PreparedScan {
  std::uint64_t global_index = 0;
  std::size_t traversal = 0;
  Timestamp stamp_us = 0;
  MapScan scan;
  std::vector<std::uint32_t> labels;  ///< The scan's labels (files or auto; empty when the traversal has none).
  double partition_ms = 0.0;
  bool has_snapshot = false;  ///< Tracker state after this scan (when a checkpoint follows it).
  TrackerSnapshot snapshot;
};

class ScanPreparer {
 public:
  ScanPreparer(const Plan& plan, const MapperConfig& config, const LabelTable& table);
  /// Prepares scan `global` (see Plan::locate); snapshot = keep the tracker state after it.
  void prepare(std::uint64_t global, bool snapshot, PreparedScan* out);
  /// Continues the dynamic filter of traversal snap.traversal from a checkpoint.
  void restore(const TrackerSnapshot& snap);
  /// The dynamic filter after the last prepared scan (nullptr before the first; for scoring).
  const DynamicFilter* dynamic_filter() const { return partitioner_ ? &partitioner_->dynamic_filter() : nullptr; }

 private:
  Partitioner& partitioner_for(std::size_t traversal);
  /// Points into the world with the map's poses.
  void deskew(const TraversalPlan& t, const VelodyneScan& scan, MapScan* out);
  /// Points into the mid-sweep sensor frame with the odometry (for the partition) → p_mid_.
  void deskew_to_mid(const TraversalPlan& t, const VelodyneScan& scan, const Eigen::Isometry3d& T_world_mid);
  const Plan& plan_;
  MapperConfig config_;
  LabelTable table_;
  std::size_t current_ = ~std::size_t{0};
  std::unique_ptr<Partitioner> partitioner_;
  std::unique_ptr<ScanLabels> labels_;     // of the current traversal
  std::vector<Eigen::Vector3f> p_mid_;     // deskewed points in the mid-sweep sensor frame
  SweepTiming timing_;                     // per point: its pose in the sweep
  std::vector<DynamicClass> classes_;
};

}  // namespace steadymap::build
