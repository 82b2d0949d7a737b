#include "steadymap/pipeline/mapper_config.h"

#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "steadymap/formats/config/config_table.h"
#include "steadymap/formats/config/config_file.h"
#include "steadymap/formats/core/error.h"

namespace steadymap {
namespace {

using Table = ConfigTable<YAML::Node, YAML::Emitter>;

void add_vec3(Table* t, const std::string& key, Eigen::Vector3d* v, const std::string& doc, const std::string& unit) {
  t->add_entry({key, doc, unit,
                [v](const YAML::Node& n) {
                  if (!n.IsSequence() || n.size() != 3) throw ConfigValueError("expected [x, y, z]");
                  *v = {config_value<double>(n[0]), config_value<double>(n[1]), config_value<double>(n[2])};
                },
                [v](YAML::Emitter& e) { e << YAML::Flow << YAML::BeginSeq << v->x() << v->y() << v->z() << YAML::EndSeq; }});
}

void add_classes(Table* t, const std::string& key, ClassSet* c, const std::string& doc) {
  t->add_entry({key, doc, "", [c](const YAML::Node& n) { *c = ClassSet::parse(config_value<std::string>(n)); },
                [c](YAML::Emitter& e) { e << c->to_string(); }});
}

/// Every key of the build configuration, in the order of pipeline/config/build_default.yaml.
Table table(MapperConfig& c) {
  Table t("see pipeline/config/build_default.yaml");
  NdtOmConfig& m = c.map;
  OccupancyParams& o = m.occupancy;
  DynamicFilterConfig& d = c.partition.dynamic;
  t.set_section_doc("map", "the NDT-OM builder (ndt_om_builder.h)");
  t.add("map.voxel_size", &m.voxel_size, "cell edge (paper: 0.6)", "m");
  add_vec3(&t, "map.submap_size", &m.tiling.size, "submap extent x, y, z, half-open tiles", "m");
  add_vec3(&t, "map.submap_origin", &m.tiling.origin, "corner of tile (0, 0, 0)", "m, world");
  add_classes(&t, "map.classes", &m.map_classes, "δm; the CLI's --map-type / --classes override it");
  t.add("map.carve_with_all_rays", &m.carve_with_all_rays, "rays ending on points outside δm still carve free space");
  t.add("map.bundle_rays", &m.bundle_rays, "one ray per distinct end cell (aimed at its points' mean, counted per point)");
  t.add("map.track_free_cells", &m.track_free_cells, "keep the log-odds of cells crossed but never hit (dense NDT-OM)");
  t.add("map.drop_statistics_when_free", &m.drop_statistics_when_free, "a cell whose log-odds falls to <= 0 loses its points");
  t.add("map.export_free_cells", &m.export_free_cells, "also write cells without points to the archive");
  t.add("map.num_threads", &m.num_threads, "ray traversal threads (at most 2 are used); the map does not depend on it");
  t.set_section_doc("occupancy", "REFERENCE §3; stored in the archive's /parameters");
  t.add("occupancy.hit_log_odds", &o.hit_log_odds, "per point that ends in a cell: log(0.6/0.4)");
  t.add("occupancy.miss_log_odds_empty", &o.miss_log_odds_empty, "per ray crossing a cell without a usable Gaussian");
  t.add("occupancy.max_ray_length", &o.max_ray_length, "farther points are ignored entirely (neither fused nor carving)", "m");
  t.add("occupancy.clamp", &o.clamp, "|log-odds| limit");
  t.add("occupancy.free_lik_min", &o.free_lik_min, "Gaussian-aware update skipped below this likelihood");
  t.add("occupancy.free_lik_scale", &o.free_lik_scale, "l' = free_lik_scale * lik + 0.5");
  t.add("occupancy.sensor_noise", &o.sensor_noise, "sigma = sensor_noise + range / range_noise_divisor", "m");
  t.add("occupancy.range_noise_divisor", &o.range_noise_divisor, "see sensor_noise");
  t.add("occupancy.stop_before_hit_cells", &o.stop_before_hit_cells, "rays stop this many voxels before their end point");
  t.add("gaussian.min_points", &m.gaussian.min_points, "fewer points: no Gaussian");
  t.add("gaussian.min_eigen_ratio", &m.gaussian.min_eigen_ratio, "eigenvalues below ratio * max are raised to it");
  t.set_section_doc("partition", "the partition f_d (partition.h)");
  t.add("partition.semantic_filter", &c.partition.semantic_filter, "classes from the labels (only where every scan has a label file)");
  t.add("partition.dynamic_filter", &c.partition.dynamic_filter, "mapping default off, as in the paper; partition-score always runs it");
  t.add("partition.label_table", &c.label_table, "label -> class YAML; \"\" = the built-in SemanticKITTI table");
  t.add("partition.movable_fraction", &d.movable_fraction, "a cluster is movable when this share of its body points has a movable label");
  t.add("partition.unlabelled_movable", &d.unlabelled_movable, "without labels every cluster may be a moving object");
  t.set_section_doc("auto_labels", "labels from geometry for traversals without a network's (auto_labels.h)");
  AutoLabelConfig& a = c.auto_labels;
  t.add("auto_labels.vehicle_max_length", &a.vehicle.max_length, "longest vehicle (long-wheelbase van)", "m");
  t.add("auto_labels.vehicle_max_width", &a.vehicle.max_width, "widest vehicle (EU Directive 96/53/EC, Annex I)", "m");
  t.add("auto_labels.vehicle_max_car_height", &a.vehicle.max_car_height, "highest passenger car (large SUV); taller ones are vans ...", "m");
  t.add("auto_labels.vehicle_min_van_length", &a.vehicle.min_van_length, "... which must show at least this much of their side", "m");
  t.add("auto_labels.vehicle_min_visible_top", &a.vehicle.min_visible_top, "lowest visible top: a low car's beltline (glass passes the beam)", "m");
  t.add("auto_labels.vehicle_max_height", &a.vehicle.max_height, "highest vehicle roof above the ground (high-roof van)", "m");
  t.add("auto_labels.vehicle_min_visible_side", &a.vehicle.min_visible_side, "the longer visible side is at least a narrow car's width", "m");
  t.add("auto_labels.vehicle_max_clearance", &a.vehicle.max_clearance, "a vehicle's lowest points lie at most this above the ground", "m");
  t.add("auto_labels.persons", &a.persons, "also label standing persons (30)");
  t.add("auto_labels.person_min_height", &a.person.min_height, "lowest head above the ground", "m");
  t.add("auto_labels.person_max_height", &a.person.max_height, "highest head above the ground", "m");
  t.add("auto_labels.person_max_side", &a.person.max_side, "longest side of a person's footprint", "m");
  t.add("auto_labels.person_max_clearance", &a.person.max_clearance, "a person's lowest points lie at most this above the ground", "m");
  t.add("auto_labels.size_tolerance", &a.size_tolerance, "slack on every size bound", "m");
  t.add("auto_labels.min_points", &a.min_points, "smaller clusters are never vehicles or persons");
  t.add("auto_labels.angle_step_deg", &a.angle_step_deg, "heading resolution of the footprint fit", "deg");
  t.add("auto_labels.box_margin", &a.box_margin, "points this close to a vehicle's footprint and below its top are part of it", "m");
  t.add("auto_labels.split_cell_size", &a.split_cell_size, "clusters larger than any vehicle are clustered again on this grid (0 = never)", "m");
  t.set_section_doc("ground", "ground removal (ground_segmentation.h)");
  t.add("ground.sectors", &d.ground.sectors, "azimuth sectors");
  t.add("ground.bin_length", &d.ground.bin_length, "range bin", "m");
  t.add("ground.max_range", &d.ground.max_range, "no ground test beyond", "m");
  t.add("ground.sensor_height", &d.ground.sensor_height, "prior sensor height above the ground", "m");
  t.add("ground.prior_tolerance", &d.ground.prior_tolerance, "first ground bin within this (+ prior_slope * range) of the prior", "m");
  t.add("ground.prior_slope", &d.ground.prior_slope, "see prior_tolerance", "m per m");
  t.add("ground.max_bin_span", &d.ground.max_bin_span, "a bin spanning more height (a vertical face) anchors no ground", "m");
  t.add("ground.max_slope", &d.ground.max_slope, "ground slope followed", "m per m");
  t.add("ground.step_tolerance", &d.ground.step_tolerance, "step between consecutive ground bins, on top of the slope", "m");
  t.add("ground.ground_threshold", &d.ground.ground_threshold, "points less than this above the ground line are ground", "m");
  t.set_section_doc("cluster", "clustering (clustering.h)");
  t.add("cluster.cell_size", &d.cluster.cell_size, "horizontal grid; touching cells connect", "m");
  t.add("cluster.min_height", &d.cluster.min_height, "lowest seed point above the ground", "m");
  t.add("cluster.max_height", &d.cluster.max_height, "highest seed point", "m");
  t.add("cluster.column_height", &d.cluster.column_height, "higher points join their cell's cluster up to this", "m");
  t.add("cluster.max_range", &d.cluster.max_range, "horizontal range of clustering", "m");
  t.add("cluster.min_points", &d.cluster.min_points, "smaller clusters are dropped ...");
  t.add("cluster.max_extent", &d.cluster.max_extent, "longer clusters are not objects", "m");
  t.add("cluster.join_distance", &d.cluster.join_distance, "... unless a movable cluster is this close: they join it", "m");
  t.add("cluster.foot_cell_size", &d.cluster.foot_cell_size, "low points join the cluster occupying their fine cell", "m");
  t.add("cluster.foot_depth", &d.cluster.foot_depth, "... down to this below the ground line", "m");
  t.set_section_doc("tracker", "cluster tracks and motion (cluster_tracker.h, cluster_motion.h)");
  t.add("tracker.gate", &d.tracker.gate, "association gate around a track's prediction", "m");
  t.add("tracker.max_unseen", &d.tracker.max_unseen, "tracks unseen this long are dropped", "s");
  t.add("tracker.velocity_window", &d.tracker.velocity_window, "registered path used for the velocity fit", "s");
  t.add("tracker.min_velocity_span", &d.tracker.min_velocity_span, "a velocity needs this much history", "s");
  t.add("tracker.min_observations", &d.tracker.min_observations, "before a track may be moving");
  t.add("tracker.moving_speed", &d.tracker.moving_speed, "vehicle-sized clusters move above this", "m/s");
  t.add("tracker.stop_speed", &d.tracker.stop_speed, "... and stop below this", "m/s");
  t.add("tracker.small_extent", &d.tracker.small_extent, "clusters shorter than this are person-sized", "m");
  t.add("tracker.moving_speed_small", &d.tracker.moving_speed_small, "person-sized clusters move above this", "m/s");
  t.add("tracker.stop_speed_small", &d.tracker.stop_speed_small, "... and stop below this", "m/s");
  t.add("tracker.icp_radius_start", &d.tracker.icp_radius_start, "registration correspondence radius, first iteration", "m");
  t.add("tracker.icp_radius_end", &d.tracker.icp_radius_end, "... last iteration", "m");
  t.add("tracker.icp_iterations", &d.tracker.icp_iterations, "registration iterations");
  t.add("tracker.icp_min_inliers", &d.tracker.icp_min_inliers, "below this matched share, the centroid shift is used");
  t.add("tracker.icp_line_weight", &d.tracker.icp_line_weight, "point-to-line weight (0 = point to point)");
  t.add("tracker.icp_from_motion", &d.tracker.icp_from_motion, "also register from the track's motion when significant and the centroid agrees");
  t.add("tracker.max_points", &d.tracker.max_points, "points kept per observation for registration");
  t.add("tracker.position_noise", &d.tracker.position_noise, "least scatter assumed of a registered position (odometry jitter)", "m");
  t.add("tracker.speed_confidence", &d.tracker.speed_confidence, "a speed must exceed a start threshold by this many standard errors", "1");
  t.add("tracker.label_motion_share", &d.tracker.label_motion_share, "share of motion-labelled points that makes a movable track moving ...", "1");
  t.add("tracker.label_motion_points", &d.tracker.label_motion_points, "... with at least this many of them, at any speed (0 = never)");
  t.add("tracker.label_still_points", &d.tracker.label_still_points, "labelled points without motion labels after which it is not moving (0 = never)");
  t.add("build.deskew", &c.deskew, "each point placed with the pose at its own time in the sweep");
  t.add("build.scan_period", &c.scan_period, "sweep duration (20 Hz)", "s");
  return t;
}

}  // namespace

std::string MapperConfig::validate() const {
  if (std::string e = map.validate(); !e.empty()) return e;
  if (std::string e = partition.validate(); !e.empty()) return e;
  if (std::string e = auto_labels.validate(); !e.empty()) return e;
  if (!(scan_period > 0.0 && scan_period < 1.0)) return "build.scan_period must be in (0, 1) s";
  return "";
}

MapperConfig parse_mapper_config(const std::string& yaml_text, const std::string& source, MapperConfig base) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(located(source, "line " + std::to_string(e.mark.line + 1), "not valid YAML: " + e.msg));
  }
  if (root.IsNull()) return base;
  if (!root.IsMap()) throw InputError(located(source, "top level", "expected a map of sections"));
  table(base).read(root, source);
  if (std::string e = base.validate(); !e.empty()) throw InputError(located(source, "", e));
  return base;
}

MapperConfig load_mapper_config(const std::string& path) {
  return parse_mapper_config(read_config_file(path, "mapper configuration"), path);
}

std::string mapper_config_to_yaml(const MapperConfig& config, bool with_threads) {
  MapperConfig copy = config;
  YAML::Emitter e;
  e.SetDoublePrecision(15);  // 0.6, not 0.59999999999999998
  e << YAML::BeginMap;
  std::string open;
  const Table keys = table(copy);
  for (const Table::Entry& f : keys.entries()) {
    if (!with_threads && f.key == "map.num_threads") continue;
    const std::string section = f.key.substr(0, f.key.find('.')), name = f.key.substr(f.key.find('.') + 1);
    if (section != open) {
      if (!open.empty()) e << YAML::EndMap;
      e << YAML::Key << section << YAML::Value << YAML::BeginMap;
      open = section;
    }
    e << YAML::Key << name << YAML::Value;
    f.write(e);
  }
  e << YAML::EndMap << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

std::string dump_mapper_config_yaml(const MapperConfig& config) {
  MapperConfig copy = config;
  return table(copy).dump("steadymap build configuration (--config): every key with its effective value.");
}

}  // namespace steadymap
