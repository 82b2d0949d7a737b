#include "steadymap/pipeline/mapper_config.h"

#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "steadymap/formats/error.h"
#include "steadymap/formats/yaml_key.h"

namespace steadymap {
namespace {

/// One configuration key: how to read it from YAML and how to write it.
struct Field {
  std::string key;  // "section.name"
  std::function<void(const YAML::Node&)> read;
  std::function<void(YAML::Emitter&)> write;
};

template <class T>
Field scalar(const std::string& key, T* value) {
  return {key, [value](const YAML::Node& n) { *value = n.as<T>(); }, [value](YAML::Emitter& e) { e << *value; }};
}
Field vec3(const std::string& key, Eigen::Vector3d* v) {
  return {key,
          [v](const YAML::Node& n) {
            if (!n.IsSequence() || n.size() != 3) throw YAML::Exception(n.Mark(), "expected [x, y, z]");
            *v = {n[0].as<double>(), n[1].as<double>(), n[2].as<double>()};
          },
          [v](YAML::Emitter& e) { e << YAML::Flow << YAML::BeginSeq << v->x() << v->y() << v->z() << YAML::EndSeq; }};
}
Field classes(const std::string& key, ClassSet* c) {
  return {key, [c](const YAML::Node& n) { *c = ClassSet::parse(n.as<std::string>()); },
          [c](YAML::Emitter& e) { e << c->to_string(); }};
}

std::vector<Field> fields(MapperConfig& c) {
  NdtOmConfig& m = c.map;
  OccupancyParams& o = m.occupancy;
  DynamicFilterConfig& d = c.partition.dynamic;
  return {
      scalar("map.voxel_size", &m.voxel_size), vec3("map.submap_size", &m.tiling.size),
      vec3("map.submap_origin", &m.tiling.origin), classes("map.classes", &m.map_classes),
      scalar("map.carve_with_all_rays", &m.carve_with_all_rays), scalar("map.bundle_rays", &m.bundle_rays),
      scalar("map.track_free_cells", &m.track_free_cells), scalar("map.drop_statistics_when_free", &m.drop_statistics_when_free),
      scalar("map.export_free_cells", &m.export_free_cells), scalar("map.num_threads", &m.num_threads),
      scalar("occupancy.hit_log_odds", &o.hit_log_odds), scalar("occupancy.miss_log_odds_empty", &o.miss_log_odds_empty),
      scalar("occupancy.max_ray_length", &o.max_ray_length), scalar("occupancy.clamp", &o.clamp),
      scalar("occupancy.free_lik_min", &o.free_lik_min), scalar("occupancy.free_lik_scale", &o.free_lik_scale),
      scalar("occupancy.sensor_noise", &o.sensor_noise), scalar("occupancy.range_noise_divisor", &o.range_noise_divisor),
      scalar("occupancy.stop_before_hit_cells", &o.stop_before_hit_cells),
      scalar("gaussian.min_points", &m.gaussian.min_points), scalar("gaussian.min_eigen_ratio", &m.gaussian.min_eigen_ratio),
      scalar("partition.semantic_filter", &c.partition.semantic_filter),
      scalar("partition.dynamic_filter", &c.partition.dynamic_filter), scalar("partition.label_table", &c.label_table),
      scalar("partition.movable_fraction", &d.movable_fraction), scalar("partition.unlabelled_movable", &d.unlabelled_movable),
      scalar("ground.sectors", &d.ground.sectors), scalar("ground.bin_length", &d.ground.bin_length),
      scalar("ground.max_range", &d.ground.max_range), scalar("ground.sensor_height", &d.ground.sensor_height),
      scalar("ground.prior_tolerance", &d.ground.prior_tolerance), scalar("ground.prior_slope", &d.ground.prior_slope),
      scalar("ground.max_bin_span", &d.ground.max_bin_span), scalar("ground.max_slope", &d.ground.max_slope),
      scalar("ground.step_tolerance", &d.ground.step_tolerance), scalar("ground.ground_threshold", &d.ground.ground_threshold),
      scalar("cluster.cell_size", &d.cluster.cell_size), scalar("cluster.min_height", &d.cluster.min_height),
      scalar("cluster.max_height", &d.cluster.max_height), scalar("cluster.column_height", &d.cluster.column_height),
      scalar("cluster.max_range", &d.cluster.max_range), scalar("cluster.min_points", &d.cluster.min_points),
      scalar("cluster.max_extent", &d.cluster.max_extent), scalar("cluster.join_distance", &d.cluster.join_distance),
      scalar("cluster.foot_cell_size", &d.cluster.foot_cell_size), scalar("cluster.foot_depth", &d.cluster.foot_depth),
      scalar("tracker.gate", &d.tracker.gate), scalar("tracker.max_unseen", &d.tracker.max_unseen),
      scalar("tracker.velocity_window", &d.tracker.velocity_window),
      scalar("tracker.min_velocity_span", &d.tracker.min_velocity_span),
      scalar("tracker.min_observations", &d.tracker.min_observations), scalar("tracker.moving_speed", &d.tracker.moving_speed),
      scalar("tracker.stop_speed", &d.tracker.stop_speed), scalar("tracker.small_extent", &d.tracker.small_extent),
      scalar("tracker.moving_speed_small", &d.tracker.moving_speed_small),
      scalar("tracker.stop_speed_small", &d.tracker.stop_speed_small), scalar("tracker.icp_radius_start", &d.tracker.icp_radius_start),
      scalar("tracker.icp_radius_end", &d.tracker.icp_radius_end), scalar("tracker.icp_iterations", &d.tracker.icp_iterations),
      scalar("tracker.icp_min_inliers", &d.tracker.icp_min_inliers), scalar("tracker.icp_line_weight", &d.tracker.icp_line_weight),
      scalar("tracker.icp_from_motion", &d.tracker.icp_from_motion), scalar("tracker.max_points", &d.tracker.max_points),
      scalar("tracker.position_noise", &d.tracker.position_noise), scalar("tracker.speed_confidence", &d.tracker.speed_confidence),
      scalar("tracker.label_motion_share", &d.tracker.label_motion_share),
      scalar("tracker.label_motion_points", &d.tracker.label_motion_points),
      scalar("tracker.label_still_points", &d.tracker.label_still_points),
      scalar("build.deskew", &c.deskew), scalar("build.scan_period", &c.scan_period),
  };
}

}  // namespace

std::string MapperConfig::validate() const {
  if (std::string e = map.validate(); !e.empty()) return e;
  if (std::string e = partition.validate(); !e.empty()) return e;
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
  std::vector<Field> all = fields(base);
  std::set<std::string> known;
  for (const Field& f : all) known.insert(f.key);
  // Structure first (non-const operator[] would turn a sequence into a map).
  for (const auto& section : root) {
    const std::string s = yaml_key_text(section.first, source);
    if (!section.second.IsMap()) throw InputError(located(source, s, "expected a map of keys"));
    for (const auto& key : section.second) {
      const std::string k = s + "." + yaml_key_text(key.first, source);
      if (!known.count(k)) throw InputError(located(source, k, "unknown key (see pipeline/config/build_default.yaml)"));
    }
  }
  const YAML::Node& croot = root;
  for (Field& f : all) {
    const std::string section = f.key.substr(0, f.key.find('.')), name = f.key.substr(f.key.find('.') + 1);
    if (!croot[section] || !croot[section][name]) continue;
    try {
      f.read(croot[section][name]);
    } catch (const YAML::Exception& e) {
      throw InputError(located(source, f.key + " (line " + std::to_string(e.mark.line + 1) + ")", "bad value: " + e.msg));
    } catch (const InputError& e) {
      throw InputError(located(source, f.key, e.what()));
    }
  }
  if (std::string e = base.validate(); !e.empty()) throw InputError(located(source, "", e));
  return base;
}

MapperConfig load_mapper_config(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(located(path, "", "cannot open mapper configuration"));
  std::stringstream text;
  text << in.rdbuf();
  return parse_mapper_config(text.str(), path);
}

std::string mapper_config_to_yaml(const MapperConfig& config, bool with_threads) {
  MapperConfig copy = config;
  YAML::Emitter e;
  e.SetDoublePrecision(15);  // 0.6, not 0.59999999999999998
  e << YAML::BeginMap;
  std::string open;
  for (Field& f : fields(copy)) {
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

}  // namespace steadymap
