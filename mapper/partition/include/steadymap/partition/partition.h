#pragma once
// The partition f_d of the paper (§IV–V): a dynamic class per lidar point, from two filters.
//  - Semantic filter: the point's label through a LabelTable (static / semi-static / dynamic).
//  - Dynamic filter: ground removal (ground_segmentation.h), clustering of the rest
//    (clustering.h), cluster centroids placed in the world with the odometry and tracked across
//    scans (cluster_tracker.h); the points of a moving cluster whose label is movable are dynamic.
//    Labels of motion classes (moving-car etc.) are motion evidence for the tracker.
// Class of a point: D if the dynamic filter finds it moving; otherwise the semantic class when the
// semantic filter is on, else S (without the semantic filter, movability is not estimated).
// Selection by δ: a point is kept when δ contains its class (ClassSet::contains).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "steadymap/formats/core/dynamic_class.h"
#include "steadymap/formats/core/pose.h"
#include "steadymap/partition/cluster_tracker.h"
#include "steadymap/partition/clustering.h"
#include "steadymap/partition/ground_segmentation.h"
#include "steadymap/partition/label_table.h"

namespace steadymap {

struct DynamicFilterConfig {
  GroundConfig ground;
  ClusterConfig cluster;
  TrackerConfig tracker;
  double movable_fraction = 0.5;   ///< A cluster is movable when at least this share of its body points (seed heights) is.
  bool unlabelled_movable = true;  ///< Without labels every cluster may be a moving object.
  std::string validate() const;
};

struct PartitionConfig {
  bool semantic_filter = true;  ///< Use the labels' classes (needs labels).
  bool dynamic_filter = true;   ///< Find moving clusters.
  DynamicFilterConfig dynamic;
  std::string validate() const;
};

/// One scan for the partition.
struct PartitionScan {
  Timestamp stamp_us = 0;
  const std::vector<Eigen::Vector3f>* points_sensor = nullptr;  ///< [m, sensor frame]
  const std::vector<std::uint32_t>* labels = nullptr;           ///< One per point, or nullptr.
  Eigen::Isometry3d T_world_sensor = Eigen::Isometry3d::Identity();  ///< Odometry pose at stamp_us (world z down).
};

/// What the dynamic filter found in a scan (for scoring and debugging).
struct DynamicFilterStats {
  std::size_t ground_points = 0;
  std::size_t clusters = 0;
  std::size_t moving_clusters = 0;
  std::size_t moving_points = 0;
};

/// The dynamic filter alone: which points belong to moving, movable clusters. Keeps tracks
/// between calls, so scans must come in time order.
class DynamicFilter {
 public:
  explicit DynamicFilter(const DynamicFilterConfig& config, const LabelTable& table = LabelTable::semantickitti());
  /// moving[i] = 1 for the points of moving clusters.
  void process(const PartitionScan& scan, std::vector<std::uint8_t>* moving, DynamicFilterStats* stats = nullptr);
  const ClusterTracker& tracker() const { return tracker_; }
  ClusterTracker& tracker() { return tracker_; }
  /// Of the last processed scan (for scoring and debugging): per point its cluster (−1 = none),
  /// the ground segmentation, and the clusters.
  const std::vector<std::int32_t>& cluster_of() const { return cluster_of_; }
  const GroundResult& ground() const { return ground_; }
  const std::vector<Cluster>& clusters() const { return clusters_; }
  /// The last scan's points in the level frame (sensor origin, world axes, z down) [m].
  const std::vector<Eigen::Vector3f>& level_points() const { return level_; }

 private:
  struct LabelVotes {
    std::uint32_t body = 0;     // points at seed heights (cluster.min_height … max_height)
    std::uint32_t movable = 0;  // … of them with a movable label
    std::uint32_t motion = 0;   // points with a motion label (class dynamic: moving-car etc.)
  };
  /// Per cluster of the last clustering (needs movable_ filled from the same labels).
  std::vector<LabelVotes> count_label_votes(const std::vector<std::uint32_t>& labels) const;
  DynamicFilterConfig config_;
  LabelTable table_;
  ClusterTracker tracker_;
  // Scratch, reused across scans.
  std::vector<Eigen::Vector3f> level_;
  GroundResult ground_;
  std::vector<std::uint8_t> movable_;
  std::vector<std::int32_t> cluster_of_;
  std::vector<Cluster> clusters_;
};

class Partitioner {
 public:
  /// Throws InputError when config.validate() fails.
  Partitioner(const PartitionConfig& config, const LabelTable& table = LabelTable::semantickitti());
  /// Classes of the scan's points. Throws InputError when the semantic filter is on and the scan
  /// has no labels, or the label count differs from the point count.
  void classify(const PartitionScan& scan, std::vector<DynamicClass>* classes, DynamicFilterStats* stats = nullptr);
  const PartitionConfig& config() const { return config_; }
  const LabelTable& table() const { return table_; }
  DynamicFilter& dynamic_filter() { return dynamic_; }
  const DynamicFilter& dynamic_filter() const { return dynamic_; }

 private:
  PartitionConfig config_;
  LabelTable table_;
  DynamicFilter dynamic_;
  std::vector<std::uint8_t> moving_;
};

}  // namespace steadymap
