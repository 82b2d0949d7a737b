#include "steadymap/pipeline/mapper_config.h"

#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "steadymap/formats/config/config_table.h"
#include "steadymap/formats/config/config_file.h"
#include "steadymap/formats/core/error.h"
#include "scan_config_table.h"

namespace steadymap {
namespace {

using Table = ScanConfigTable;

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
  add_scan_config_keys(&t, &c);
  return t;
}

}  // namespace

std::string MapperConfig::validate() const {
  if (std::string e = map.validate(); !e.empty()) return e;
  return ScanConfig::validate();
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
