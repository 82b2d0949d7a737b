#include "scan_preparer.h"

#include <chrono>
#include <cmath>

#include "steadymap/converters/semantickitti.h"

namespace steadymap::build {
namespace {

constexpr double kTwoPi = 6.283185307179586;
constexpr int kDeskewPoses = 32;  // poses per sweep; ≤ 1 ms apart at 20 Hz

}  // namespace

ScanPreparer::ScanPreparer(const Plan& plan, const MapperConfig& config, const LabelTable& table)
    : plan_(plan), config_(config), table_(table) {}

Partitioner& ScanPreparer::partitioner_for(std::size_t traversal) {
  if (traversal != current_) {
    PartitionConfig pc = config_.partition;
    pc.semantic_filter = pc.semantic_filter && plan_.traversals[traversal].labelled;
    partitioner_ = std::make_unique<Partitioner>(pc, table_);
    current_ = traversal;
  }
  return *partitioner_;
}

void ScanPreparer::restore(const TrackerSnapshot& snap) {
  partitioner_for(snap.traversal).dynamic_filter().tracker().restore(snap.tracks, snap.next_id, snap.last_stamp);
}

void ScanPreparer::sweep_fractions(const VelodyneScan& scan) {
  // A point's time in the sweep: its own stamp (.png), else its azimuth within the sweep measured
  // from the first point of its ring (rings are stored in azimuth order from the sweep start).
  const std::size_t n = scan.size();
  const Timestamp period = static_cast<Timestamp>(config_.scan_period * 1e6);
  fraction_.resize(n);
  double first_azimuth[32] = {0.0};
  bool seen[32] = {false};
  const bool stamped = scan.point_stamps_us.size() == n;
  const bool ringed = scan.ring.size() == n;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f& p = scan.points_sensor[i];
    double f = 0.0;
    if (stamped) {
      f = static_cast<double>(scan.point_stamps_us[i] - scan.stamp_us) / period;
    } else {
      const int r = ringed ? scan.ring[i] % 32 : 0;
      const double az = std::atan2(p.y(), p.x());
      if (!seen[r]) {
        first_azimuth[r] = az;
        seen[r] = true;
      }
      f = std::fmod(az - first_azimuth[r] + 2 * kTwoPi, kTwoPi) / kTwoPi;
    }
    fraction_[i] = static_cast<std::uint8_t>(std::clamp(static_cast<int>(std::lround(f * (kDeskewPoses - 1))), 0, kDeskewPoses - 1));
  }
}

template <class PoseFn>
void ScanPreparer::sweep_poses(const VelodyneScan& scan, const PoseFn& pose, Eigen::Isometry3d* poses) const {
  const Timestamp period = static_cast<Timestamp>(config_.scan_period * 1e6);
  for (int k = 0; k < kDeskewPoses; ++k) {
    poses[k] = config_.deskew ? pose(scan.stamp_us + period * k / (kDeskewPoses - 1)) : pose(scan.stamp_us + period / 2);
  }
}

void ScanPreparer::deskew(const TraversalPlan& t, const VelodyneScan& scan, MapScan* out) {
  const Timestamp period = static_cast<Timestamp>(config_.scan_period * 1e6);
  out->origin_world = t.pose(scan.stamp_us + period / 2).translation();
  Eigen::Isometry3d poses[kDeskewPoses];
  sweep_poses(scan, [&](Timestamp s) { return t.pose(s); }, poses);
  out->points_world.resize(scan.size());
  for (std::size_t i = 0; i < scan.size(); ++i) out->points_world[i] = poses[fraction_[i]] * scan.points_sensor[i].cast<double>();
}

void ScanPreparer::deskew_to_mid(const TraversalPlan& t, const VelodyneScan& scan, const Eigen::Isometry3d& T_world_mid) {
  Eigen::Isometry3d poses[kDeskewPoses];
  sweep_poses(scan, [&](Timestamp s) { return t.odometry_pose(s); }, poses);
  const Eigen::Isometry3d T_mid_world = T_world_mid.inverse();
  for (Eigen::Isometry3d& P : poses) P = T_mid_world * P;
  p_mid_.resize(scan.size());
  for (std::size_t i = 0; i < scan.size(); ++i) p_mid_[i] = (poses[fraction_[i]] * scan.points_sensor[i].cast<double>()).cast<float>();
}

void ScanPreparer::prepare(std::uint64_t global, bool snapshot, PreparedScan* out) {
  const auto [ti, si] = plan_.locate(global);
  const TraversalPlan& t = plan_.traversals[ti];
  Partitioner& partition = partitioner_for(ti);
  out->global_index = global;
  out->traversal = ti;
  out->stamp_us = t.stamps[si];
  const VelodyneScan scan = t.traversal.read_scan(out->stamp_us);
  sweep_fractions(scan);
  deskew(t, scan, &out->scan);
  const bool labels = t.labelled;
  out->labels.clear();
  if (labels) out->labels = t.traversal.read_scan_labels(out->stamp_us, scan.size());
  out->scan.classes.clear();
  const PartitionConfig& pc = partition.config();
  if (pc.semantic_filter || pc.dynamic_filter) {
    const auto start = std::chrono::steady_clock::now();
    // The partition sees the points deskewed with the odometry, in the mid-sweep sensor frame.
    const Eigen::Isometry3d T_mid = t.odometry_pose(out->stamp_us + static_cast<Timestamp>(config_.scan_period * 5e5));
    deskew_to_mid(t, scan, T_mid);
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
    out->snapshot = {ti, tr.tracks(), tr.next_id(), tr.last_stamp()};
  }
}

}  // namespace steadymap::build
