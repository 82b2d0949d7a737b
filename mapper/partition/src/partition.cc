#include "steadymap/partition/partition.h"

#include "steadymap/formats/core/error.h"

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

std::vector<DynamicFilter::LabelVotes> DynamicFilter::count_label_votes(const std::vector<std::uint32_t>& labels) const {
  std::vector<LabelVotes> votes(clusters_.size());
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (cluster_of_[i] < 0) continue;
    LabelVotes& v = votes[cluster_of_[i]];
    v.motion += table_.class_of(labels[i]) == DynamicClass::kDynamic ? 1 : 0;
    // Only the body (seed heights) votes on movability: the ground under a person's feet or the
    // canopy over him joins his cluster but must not outvote him.
    const float h = ground_.height_above_ground[i];
    if (!(h >= config_.cluster.min_height && h <= config_.cluster.max_height)) continue;
    ++v.body;
    v.movable += movable_[i];
  }
  return votes;
}

void DynamicFilter::process(const PartitionScan& scan, std::vector<std::uint8_t>* moving, DynamicFilterStats* stats) {
  const std::vector<Eigen::Vector3f>& p = *scan.points_sensor;
  steadymap::level_points(p, scan.T_world_sensor, &level_);
  segment_ground(level_, config_.ground, &ground_);
  if (scan.labels) {
    movable_.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) movable_[i] = table_.movable((*scan.labels)[i]) ? 1 : 0;
  }
  cluster_points(level_, ground_.height_above_ground, scan.labels ? &movable_ : nullptr, config_.cluster, &cluster_of_, &clusters_);

  const std::vector<LabelVotes> votes = scan.labels ? count_label_votes(*scan.labels) : std::vector<LabelVotes>(clusters_.size());
  std::vector<TrackedCluster> tracked(clusters_.size());
  for (std::size_t k = 0; k < clusters_.size(); ++k) {
    tracked[k].centroid_world = scan.T_world_sensor.translation() + clusters_[k].centroid_level;
    tracked[k].extent = (clusters_[k].max_xy - clusters_[k].min_xy).maxCoeff();
    tracked[k].labelled = scan.labels != nullptr;
    tracked[k].movable = scan.labels ? votes[k].movable >= config_.movable_fraction * votes[k].body : config_.unlabelled_movable;
    tracked[k].motion_labels = votes[k].motion;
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
