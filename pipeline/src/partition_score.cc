#include "steadymap/pipeline/partition_score.h"

#include <cmath>
#include <cstdio>
#include <unordered_map>

#include <nlohmann/json.hpp>

#include "steadymap/converters/truth.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/partition/partition.h"
#include "steadymap/pipeline/build_plan.h"
#include "steadymap/pipeline/scan_preparer.h"

namespace steadymap {
namespace {

unsigned long long u(std::uint64_t v) { return static_cast<unsigned long long>(v); }

double ratio(std::uint64_t a, std::uint64_t b) { return b ? static_cast<double>(a) / b : 0.0; }

void finish(PartitionScore* s) {
  s->SA = ratio(s->static_kept, s->truth_static + s->truth_semi_static);
  s->DA = ratio(s->dynamic_removed, s->truth_dynamic);
  s->AA = std::sqrt(s->SA * s->DA);
  s->semi_static_recall = ratio(s->semi_static_removed, s->truth_semi_static);
  s->static_kept_by_semantic = ratio(s->static_labelled_static, s->truth_static);
  s->static_label_precision = ratio(s->static_labelled_static, s->labelled_static);
  s->combined_static_kept_rate = ratio(s->combined_static_kept, s->truth_static);
  s->combined_nonstatic_removed_rate = ratio(s->combined_nonstatic_removed, s->truth_semi_static + s->truth_dynamic);
}


/// Where the dynamic filter lost the truth-dynamic points it kept, and which static points it removed.
void tally_misses(const DynamicFilter& filter, const std::vector<std::uint8_t>& truth, const std::vector<DynamicClass>& classes,
                  double cluster_range, PartitionMisses* m) {
  const std::vector<std::int32_t>& cluster_of = filter.cluster_of();
  const GroundResult& ground = filter.ground();
  const std::vector<Eigen::Vector3f>& level = filter.level_points();
  std::unordered_map<std::uint64_t, const Track*> track_by_id;
  for (const Track& t : filter.tracker().tracks()) track_by_id[t.id] = &t;
  const std::vector<std::uint64_t>& track_ids = filter.tracker().last_track_ids();
  std::vector<std::uint8_t> holds_dynamic(filter.clusters().size(), 0);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (cluster_of[i] >= 0 && truth[i] == 2) holds_dynamic[cluster_of[i]] = 1;
  }
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const bool removed = classes[i] == DynamicClass::kDynamic;
    const std::int32_t k = cluster_of[i];
    if (truth[i] != 2) {
      if (removed) ++(holds_dynamic[k] ? m->static_removed_beside_dynamic : m->static_removed_false_track);
      continue;
    }
    if (removed) continue;
    if (k >= 0) {
      const Track* t = track_by_id.at(track_ids[k]);
      ++(t->movable ? m->not_moving : m->not_movable);
    } else if (!std::isfinite(ground.height_above_ground[i])) {
      ++m->no_ground_estimate;
    } else if (level[i].head<2>().norm() > cluster_range) {
      ++m->beyond_cluster_range;
    } else {
      ++(ground.is_ground[i] ? m->ground : m->unclustered);
    }
  }
}

}  // namespace

BuildOptions scoring_build_options(const PartitionScoreOptions& o) {
  BuildOptions bo;
  bo.traversals = {o.traversal};
  bo.poses = o.poses;
  bo.extrinsics_dir = o.extrinsics_dir;
  bo.max_scans = o.max_scans;
  bo.map_classes = ClassSet::static_only();  // demands labels for every scan
  bo.labels = o.labels;
  bo.config = o.config;
  return bo;
}

PartitionScore score_partition(const PartitionScoreOptions& o) {
  BuildOptions bo = scoring_build_options(o);
  bo.config.partition.semantic_filter = false;  // classes from the dynamic filter alone; labels still gate movability
  bo.config.partition.dynamic_filter = true;
  if (std::string e = bo.config.validate(); !e.empty()) throw InputError("partition-score config: " + e);
  const build::Plan plan = build::make_plan(bo);
  const LabelTable table = o.config.label_table.empty() ? LabelTable::semantickitti() : LabelTable::load(o.config.label_table);
  build::ScanPreparer preparer(plan, bo.config, table);
  const build::TraversalPlan& t = plan.traversals.front();
  if (t.source->format() != "robotcar") {
    throw InputError(located(t.dir, "", std::string("partition-score needs the simulator's truth (truth/ of a RobotCar-layout traversal written by "
                                                    "steadymap simulate); this is a ") + t.source->format() + " sequence without it"));
  }
  PartitionScore s;
  s.poses_used = t.poses_used;
  s.labels_used = t.labels.description;
  build::PreparedScan ps;
  for (std::uint64_t g = 0; g < plan.total_scans; ++g) {
    preparer.prepare(g, false, &ps);
    const std::size_t n = ps.scan.points_world.size();
    const std::vector<std::uint8_t> truth = read_truth_classes(truth_classes_path(t.dir, ps.stamp_us), n);
    for (std::size_t i = 0; i < n; ++i) {
      const bool moving = ps.scan.classes[i] == DynamicClass::kDynamic;
      const DynamicClass semantic = table.class_of(ps.labels[i]);
      const bool kept_static_map = !moving && semantic == DynamicClass::kStatic;
      s.labelled_static += semantic == DynamicClass::kStatic;
      switch (truth[i]) {
        case 0:
          ++s.truth_static;
          s.static_kept += !moving;
          s.static_labelled_static += semantic == DynamicClass::kStatic;
          s.combined_static_kept += kept_static_map;
          break;
        case 1:
          ++s.truth_semi_static;
          s.static_kept += !moving;
          s.semi_static_removed += semantic != DynamicClass::kStatic;
          s.combined_nonstatic_removed += !kept_static_map;
          break;
        default:
          ++s.truth_dynamic;
          s.dynamic_removed += moving;
          s.combined_nonstatic_removed += !kept_static_map;
      }
    }
    tally_misses(*preparer.dynamic_filter(), truth, ps.scan.classes, bo.config.partition.dynamic.cluster.max_range, &s.misses);
    s.points += n;
    ++s.scans;
    s.partition_ms_mean += ps.partition_ms;
    s.partition_ms_max = std::max(s.partition_ms_max, ps.partition_ms);
  }
  s.partition_ms_mean /= std::max<std::uint64_t>(1, s.scans);
  finish(&s);
  return s;
}

std::string partition_score_to_text(const PartitionScore& s) {
  // Fixed lines through a buffer; the poses description (paths, any length) appended as a string.
  char buf[1536];
  std::snprintf(buf, sizeof buf,
                "scans %llu, points %llu (truth: static %llu, semi-static %llu, dynamic %llu)\n"
                "dynamic filter:  SA %.4f  DA %.4f  AA %.4f   (semi-static counts as static)\n"
                "semantic filter: semi-static recall %.4f, static points labelled static %.4f, precision of static labels %.4f\n"
                "combined (S):    static kept %.4f, semi-static + dynamic removed %.4f\n"
                "dynamic kept:    no ground estimate %llu, beyond cluster range %llu, ground %llu, unclustered %llu,\n"
                "                 not movable %llu, not moving %llu\n"
                "static removed:  false tracks %llu, beside dynamic points %llu\n"
                "partition time:  %.2f ms per scan on average, %.2f ms at most\n",
                u(s.scans), u(s.points), u(s.truth_static), u(s.truth_semi_static), u(s.truth_dynamic), s.SA, s.DA, s.AA,
                s.semi_static_recall, s.static_kept_by_semantic, s.static_label_precision, s.combined_static_kept_rate, s.combined_nonstatic_removed_rate,
                u(s.misses.no_ground_estimate), u(s.misses.beyond_cluster_range), u(s.misses.ground), u(s.misses.unclustered),
                u(s.misses.not_movable), u(s.misses.not_moving), u(s.misses.static_removed_false_track),
                u(s.misses.static_removed_beside_dynamic), s.partition_ms_mean, s.partition_ms_max);
  return std::string(buf) + "poses: " + s.poses_used + "\nlabels: " + s.labels_used + "\n";
}

std::string partition_score_to_json(const PartitionScore& s) {
  const PartitionMisses& m = s.misses;
  const nlohmann::json j = {
      {"scans", s.scans}, {"points", s.points}, {"truth_static", s.truth_static},
      {"truth_semi_static", s.truth_semi_static}, {"truth_dynamic", s.truth_dynamic}, {"SA", s.SA}, {"DA", s.DA},
      {"AA", s.AA}, {"semi_static_recall", s.semi_static_recall}, {"static_kept_by_semantic", s.static_kept_by_semantic},
      {"static_label_precision", s.static_label_precision},
      {"combined_static_kept", s.combined_static_kept_rate}, {"combined_nonstatic_removed", s.combined_nonstatic_removed_rate},
      {"partition_ms_mean", s.partition_ms_mean}, {"partition_ms_max", s.partition_ms_max},
      {"dynamic_kept", {{"no_ground_estimate", m.no_ground_estimate}, {"beyond_cluster_range", m.beyond_cluster_range},
                        {"ground", m.ground}, {"unclustered", m.unclustered}, {"not_movable", m.not_movable},
                        {"not_moving", m.not_moving}}},
      {"static_removed", {{"false_track", m.static_removed_false_track}, {"beside_dynamic", m.static_removed_beside_dynamic}}}};
  return j.dump();
}

}  // namespace steadymap
