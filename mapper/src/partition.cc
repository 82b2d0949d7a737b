#include "steadymap/mapper/partition.h"

#include "steadymap/formats/error.h"

namespace steadymap {

std::string DynamicFilterConfig::validate() const {
  for (const std::string& e : {ground.validate(), cluster.validate(), tracker.validate()}) {
    if (!e.empty()) return e;
  }
  if (!(movable_fraction >= 0.0 && movable_fraction <= 1.0)) return "dynamic.movable_fraction must be in [0, 1]";
  return "";
}

std::string PartitionConfig::validate() const { return dynamic.validate(); }

DynamicFilter::DynamicFilter(const DynamicFilterConfig& config, const LabelTable& table)
    : config_(config), table_(table), tracker_(config.tracker) {}

void DynamicFilter::process(const PartitionScan& scan, std::vector<std::uint8_t>* moving, DynamicFilterStats* stats) {
  const std::vector<Eigen::Vector3f>& p = *scan.points_sensor;
  const Eigen::Matrix3f R = scan.T_world_sensor.linear().cast<float>();
  level_.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) level_[i] = R * p[i];
  segment_ground(level_, config_.ground, &ground_);
  if (scan.labels) {
    movable_.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) movable_[i] = table_.movable((*scan.labels)[i]) ? 1 : 0;
  }
  cluster_points(level_, ground_.height_above_ground, scan.labels ? &movable_ : nullptr, config_.cluster, &cluster_of_, &clusters_);

  // Movability of each cluster from its labels.
  std::vector<std::uint32_t> movable_votes(clusters_.size(), 0);
  if (scan.labels) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (cluster_of_[i] >= 0 && movable_[i]) ++movable_votes[cluster_of_[i]];
    }
  }
  std::vector<TrackedCluster> tracked(clusters_.size());
  for (std::size_t k = 0; k < clusters_.size(); ++k) {
    tracked[k].centroid_world = scan.T_world_sensor.translation() + clusters_[k].centroid_level;
    tracked[k].extent = (clusters_[k].max_xy - clusters_[k].min_xy).maxCoeff();
    tracked[k].labelled = scan.labels != nullptr;
    tracked[k].movable = scan.labels ? movable_votes[k] >= config_.movable_fraction * clusters_[k].points
                                     : config_.unlabelled_movable;
  }
  const Eigen::Vector2f origin_xy = scan.T_world_sensor.translation().head<2>().cast<float>();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (cluster_of_[i] >= 0) tracked[cluster_of_[i]].points_xy.push_back(origin_xy + level_[i].head<2>());
  }
  const std::vector<std::uint8_t> cluster_moving = tracker_.update(scan.stamp_us, tracked);
  moving->assign(p.size(), 0);
  std::size_t moving_points = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (cluster_of_[i] >= 0 && cluster_moving[cluster_of_[i]]) {
      (*moving)[i] = 1;
      ++moving_points;
    }
  }
  if (stats) {
    stats->ground_points = 0;
    for (std::uint8_t g : ground_.is_ground) stats->ground_points += g;
    stats->clusters = clusters_.size();
    stats->moving_clusters = 0;
    for (std::uint8_t m : cluster_moving) stats->moving_clusters += m;
    stats->moving_points = moving_points;
  }
}

Partitioner::Partitioner(const PartitionConfig& config, const LabelTable& table)
    : config_(config), table_(table), dynamic_(config.dynamic, table) {
  const std::string error = config.validate();
  if (!error.empty()) throw InputError("partition config: " + error);
}

void Partitioner::classify(const PartitionScan& scan, std::vector<DynamicClass>* classes, DynamicFilterStats* stats) {
  const std::size_t n = scan.points_sensor->size();
  if (scan.labels && scan.labels->size() != n) {
    throw InputError("partition: " + std::to_string(scan.labels->size()) + " labels for " + std::to_string(n) +
                     " points in scan " + std::to_string(scan.stamp_us));
  }
  if (config_.semantic_filter && !scan.labels) {
    throw InputError("partition: the semantic filter needs labels, scan " + std::to_string(scan.stamp_us) + " has none");
  }
  classes->assign(n, DynamicClass::kStatic);
  if (config_.semantic_filter) {
    for (std::size_t i = 0; i < n; ++i) (*classes)[i] = table_.class_of((*scan.labels)[i]);
  }
  if (config_.dynamic_filter) {
    dynamic_.process(scan, &moving_, stats);
    for (std::size_t i = 0; i < n; ++i) {
      if (moving_[i]) (*classes)[i] = DynamicClass::kDynamic;
    }
  }
}

}  // namespace steadymap
