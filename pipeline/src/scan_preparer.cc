#include "steadymap/pipeline/scan_preparer.h"

#include <chrono>
#include <cmath>

namespace steadymap::build {
ScanPreparer::ScanPreparer(const Plan& plan, const MapperConfig& config, const LabelTable& table)
    : plan_(plan), config_(config), table_(table) {}

Partitioner& ScanPreparer::partitioner_for(std::size_t traversal) {
  if (traversal != current_) {
    PartitionConfig pc = config_.partition;
    pc.semantic_filter = pc.semantic_filter && plan_.traversals[traversal].labelled;
    partitioner_ = std::make_unique<Partitioner>(pc, table_);
    labels_ = std::make_unique<ScanLabels>(plan_.traversals[traversal].labels, config_);
    current_ = traversal;
  }
  return *partitioner_;
}

void ScanPreparer::restore(const TrackerSnapshot& snap) {
  partitioner_for(snap.traversal).dynamic_filter().tracker().restore(snap.tracks, snap.next_id, snap.last_stamp, snap.motion_labels_seen);
}

void ScanPreparer::deskew(const TraversalPlan& t, const VelodyneScan& scan, MapScan* out) {
  const Timestamp mid = t.sweep_stamp(scan.stamp_us, config_.scan_period);
  out->origin_world = t.pose(mid).translation();
  const bool own_time = config_.deskew && !t.compensated;
  deskew_sweep(scan, timing_, [&](Timestamp s) { return t.pose(own_time ? s : mid); }, &out->points_world);
}

void ScanPreparer::deskew_to_mid(const TraversalPlan& t, const VelodyneScan& scan, const Eigen::Isometry3d& T_world_mid) {
  const Eigen::Isometry3d T_mid_world = T_world_mid.inverse();
  const Timestamp mid = t.sweep_stamp(scan.stamp_us, config_.scan_period);
  const bool own_time = config_.deskew && !t.compensated;
  deskew_sweep(scan, timing_, [&](Timestamp s) { return T_mid_world * t.odometry_pose(own_time ? s : mid); }, &p_mid_);
}

void ScanPreparer::prepare(std::uint64_t global, bool snapshot, PreparedScan* out) {
  const auto [ti, si] = plan_.locate(global);
  const TraversalPlan& t = plan_.traversals[ti];
  Partitioner& partition = partitioner_for(ti);
  out->global_index = global;
  out->traversal = ti;
  out->stamp_us = t.stamps[si];
  const VelodyneScan scan = t.source->read_scan(out->stamp_us);
  timing_.compute(scan, config_.scan_period);
  deskew(t, scan, &out->scan);
  const bool labels = t.labelled;
  const PartitionConfig& pc = partition.config();
  const bool partitioned = pc.semantic_filter || pc.dynamic_filter;
  const auto start = std::chrono::steady_clock::now();
  // The partition and the auto labeller see the points deskewed with the odometry, in the
  // mid-sweep sensor frame.
  const Eigen::Isometry3d T_mid = t.odometry_pose(t.sweep_stamp(out->stamp_us, config_.scan_period));
  if (partitioned || (labels && labels_->is_auto())) deskew_to_mid(t, scan, T_mid);
  out->labels.clear();
  if (labels) labels_->read(out->stamp_us, scan.size(), p_mid_, T_mid, &out->labels);
  out->scan.classes.clear();
  if (partitioned) {
    PartitionScan ps;
    ps.stamp_us = out->stamp_us;
    ps.points_sensor = &p_mid_;
    ps.labels = labels ? &out->labels : nullptr;
    ps.T_world_sensor = T_mid;
    partition.classify(ps, &out->scan.classes);
    out->partition_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  }
  out->has_snapshot = snapshot;
  if (snapshot) {
    const ClusterTracker& tr = partition.dynamic_filter().tracker();
    out->snapshot = {ti, tr.tracks(), tr.next_id(), tr.last_stamp(), tr.motion_labels_seen()};
  }
}

}  // namespace steadymap::build
