// The --config file of `steadymap localize` (localize_config.h): the `localizer:` keys below.
#include "steadymap/pipeline/localize_config.h"

#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "steadymap/formats/error.h"
#include "steadymap/formats/yaml_key.h"

namespace steadymap {
namespace {

using Setter = std::function<void(const YAML::Node&)>;

template <typename T>
Setter set(T* field) {
  return [field](const YAML::Node& n) { *field = n.as<T>(); };
}

void add_axis(std::map<std::string, Setter>* keys, const std::string& name, MotionAxisNoise* a) {
  (*keys)["motion." + name + ".trans_coeff"] = set(&a->trans_coeff);
  (*keys)["motion." + name + ".yaw_coeff"] = set(&a->yaw_coeff);
  (*keys)["motion." + name + ".offset"] = set(&a->offset);
}

std::map<std::string, Setter> localizer_keys(NdtMclConfig* c) {
  std::map<std::string, Setter> k;
  k["num_particles"] = set(&c->num_particles);
  k["search_particles"] = set(&c->search_particles);
  k["seed"] = set(&c->seed);
  k["num_threads"] = set(&c->num_threads);
  add_axis(&k, "x", &c->motion.x);
  add_axis(&k, "y", &c->motion.y);
  add_axis(&k, "yaw", &c->motion.yaw);
  k["motion.gap_translation"] = set(&c->motion.gap_translation);
  MeasurementConfig& m = c->measurement;
  k["measurement.model"] = [&m](const YAML::Node& n) {
    const std::string v = n.as<std::string>();
    if (v != "d2d" && v != "loglik") throw YAML::Exception(n.Mark(), "expected d2d or loglik, found " + v);
    m.model = v == "d2d" ? ScoreModel::kD2dNdtMcl : ScoreModel::kNormalizedLogLik;
  };
  k["measurement.neighbours"] = [&m](const YAML::Node& n) {
    const std::string v = n.as<std::string>();
    if (v != "containing" && v != "faces") throw YAML::Exception(n.Mark(), "expected containing or faces, found " + v);
    m.neighbours = v == "containing" ? MapNeighbours::kContaining : MapNeighbours::kFaces;
  };
  k["measurement.d2"] = set(&m.d2);
  k["measurement.d3"] = set(&m.d3);
  k["measurement.d4"] = set(&m.d4);
  k["measurement.loglik_scale"] = set(&m.loglik_scale);
  k["measurement.loglik_max_mahalanobis"] = set(&m.loglik_max_mahalanobis);
  k["measurement.inlier_mahalanobis"] = set(&m.inlier_mahalanobis);
  k["measurement.scan_min_points"] = set(&m.scan_min_points);
  k["measurement.scan_min_eigen_ratio"] = set(&m.scan_min_eigen_ratio);
  k["measurement.max_scan_cells"] = set(&m.max_scan_cells);
  k["measurement.coarse_until_converged"] = set(&m.coarse_until_converged);
  k["measurement.coarse_min_position_std"] = set(&m.coarse_min_position_std);
  k["measurement.shared_rotation_max_yaw_std"] = set(&m.shared_rotation_max_yaw_std);
  k["resampling.ess_fraction"] = set(&c->resampling.ess_fraction);
  k["resampling.every_update_while_searching"] = set(&c->resampling.every_update_while_searching);
  RougheningConfig& r = c->roughening;
  k["roughening.enabled"] = set(&r.enabled);
  k["roughening.xy_fraction"] = set(&r.xy_fraction);
  k["roughening.xy_min"] = set(&r.xy_min);
  k["roughening.xy_max"] = set(&r.xy_max);
  k["roughening.yaw_fraction"] = set(&r.yaw_fraction);
  k["roughening.yaw_min"] = set(&r.yaw_min);
  k["roughening.yaw_max"] = set(&r.yaw_max);
  StatusConfig& s = c->status;
  k["status.converged_position_std"] = set(&s.converged_position_std);
  k["status.converged_yaw_std"] = set(&s.converged_yaw_std);
  k["status.min_match_fraction"] = set(&s.min_match_fraction);
  k["status.accept_match_fraction"] = set(&s.accept_match_fraction);
  k["status.relative_match_fraction"] = set(&s.relative_match_fraction);
  k["status.match_level_updates"] = set(&s.match_level_updates);
  k["status.lost_after_bad_updates"] = set(&s.lost_after_bad_updates);
  k["status.recovered_after_good_updates"] = set(&s.recovered_after_good_updates);
  k["status.max_initialising_updates"] = set(&s.max_initialising_updates);
  k["status.recovery_enabled"] = set(&s.recovery_enabled);
  k["status.recovery_fraction"] = set(&s.recovery_fraction);
  k["status.recovery_interval"] = set(&s.recovery_interval);
  k["status.recovery_radius_initial"] = set(&s.recovery_radius_initial);
  k["status.recovery_yaw_initial"] = set(&s.recovery_yaw_initial);
  k["status.recovery_radius_growth"] = set(&s.recovery_radius_growth);
  k["status.recovery_radius_max"] = set(&s.recovery_radius_max);
  RefinementConfig& f = c->refinement;
  k["refinement.enabled"] = set(&f.enabled);
  k["refinement.max_iterations"] = set(&f.max_iterations);
  k["refinement.min_step_xy"] = set(&f.min_step_xy);
  k["refinement.min_step_yaw"] = set(&f.min_step_yaw);
  k["refinement.max_correction_xy"] = set(&f.max_correction_xy);
  k["refinement.max_correction_yaw"] = set(&f.max_correction_yaw);
  k["refinement.prior_std_z"] = set(&f.prior_std_z);
  k["refinement.max_correction_z"] = set(&f.max_correction_z);
  k["refinement.ground_height_while_lost"] = set(&f.ground_height_while_lost);
  k["refinement.ground_search_z"] = set(&f.ground_search_z);
  k["refinement.prior_min_std_xy"] = set(&f.prior_min_std_xy);
  k["refinement.prior_min_std_yaw"] = set(&f.prior_min_std_yaw);
  k["refinement.max_mahalanobis"] = set(&f.max_mahalanobis);
  k["refinement.scan_merge_factor"] = set(&f.scan_merge_factor);
  k["refinement.max_points"] = set(&f.max_points);
  k["refinement.shift_particles"] = set(&f.shift_particles);
  k["refinement.scan_min_points"] = set(&f.scan_min_points);
  k["map.load_radius"] = set(&c->map.load_radius);
  k["map.max_cached_submaps"] = set(&c->map.max_cached_submaps);
  k["map.coarse_factor"] = set(&c->map.coarse_factor);
  return k;
}

/// Applies every leaf of `node` (dotted path `prefix`) through the key table.
void apply(const YAML::Node& node, const std::string& prefix, const std::map<std::string, Setter>& keys,
           const std::string& file) {
  for (const auto& entry : node) {
    const std::string key = (prefix.empty() ? "" : prefix + ".") + yaml_key_text(entry.first, file);
    if (entry.second.IsMap()) {
      apply(entry.second, key, keys, file);
      continue;
    }
    const auto it = keys.find(key);
    if (it == keys.end()) throw InputError(located(file, "localizer." + key, "unknown key"));
    try {
      it->second(entry.second);
    } catch (const YAML::Exception& e) {
      throw InputError(located(file, "localizer." + key + " (line " + std::to_string(e.mark.line + 1) + ")",
                               "bad value: " + e.msg));
    }
  }
}

}  // namespace

LocalizeConfig load_localize_config(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(located(path, "", "cannot open the localize configuration"));
  std::stringstream text;
  text << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(text.str());
  } catch (const YAML::Exception& e) {
    throw InputError(located(path, "line " + std::to_string(e.mark.line + 1), "not valid YAML: " + e.msg));
  }
  LocalizeConfig config;
  if (root.IsNull()) return config;
  if (!root.IsMap()) throw InputError(located(path, "top level", "expected a map of sections"));
  YAML::Node rest(YAML::NodeType::Map);
  for (const auto& section : root) {
    const std::string name = yaml_key_text(section.first, path);
    if (name != "localizer") {
      rest[name] = section.second;
      continue;
    }
    if (!section.second.IsMap()) throw InputError(located(path, "localizer", "expected a map of keys"));
    apply(section.second, "", localizer_keys(&config.mcl), path);
  }
  if (const std::string error = config.mcl.validate(); !error.empty()) throw InputError(located(path, "localizer", error));
  if (rest.size() > 0) {
    YAML::Emitter out;
    out << rest;
    config.mapper_yaml = out.c_str();
  }
  return config;
}

}  // namespace steadymap
