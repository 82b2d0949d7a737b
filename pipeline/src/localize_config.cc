// The --config file of `steadymap localize` (localize_config.h): the `localizer:` and `quality:` keys below.
#include "steadymap/pipeline/localize_config.h"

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

void add_axis(Table* t, const std::string& name, MotionAxisNoise* a, const std::string& unit) {
  const std::string key = "localizer.motion." + name;
  t->add(key + ".trans_coeff", &a->trans_coeff, "sigma per metre travelled", unit + "/m");
  t->add(key + ".yaw_coeff", &a->yaw_coeff, "sigma per radian turned", unit + "/rad");
  t->add(key + ".offset", &a->offset, "sigma added at every prediction", unit);
}

void add_measurement(Table* t, MeasurementConfig* m) {
  const std::string k = "localizer.measurement.";
  t->add_choice(k + "model", &m->model, {{"d2d", ScoreModel::kD2dNdtMcl}, {"loglik", ScoreModel::kNormalizedLogLik}},
                "particle weight: NDT-MCL's D2D score or the normalised log-likelihood");
  t->add_choice(k + "neighbours", &m->neighbours, {{"containing", MapNeighbours::kContaining}, {"faces", MapNeighbours::kFaces}},
                "map cells paired with a scan cell: the containing one, or also its 6 face neighbours");
  t->add(k + "d2", &m->d2, "width of the D2D term exp(-d2 l / 2)");
  t->add(k + "d3", &m->d3, "constant per matched pair in the D2D score");
  t->add(k + "d4", &m->d4, "weight of the Gaussian term in the D2D score");
  t->add(k + "loglik_scale", &m->loglik_scale, "beta of loglik: effective number of independent cells");
  t->add(k + "loglik_max_mahalanobis", &m->loglik_max_mahalanobis, "l_max of loglik (squared Mahalanobis cap)");
  t->add(k + "inlier_mahalanobis", &m->inlier_mahalanobis, "a pair with l below this is an inlier (match fraction)");
  t->add(k + "scan_min_points", &m->scan_min_points, "scan cells with fewer points get no Gaussian");
  t->add(k + "scan_min_eigen_ratio", &m->scan_min_eigen_ratio, "eigenvalue floor ratio of scan cell covariances");
  t->add(k + "max_scan_cells", &m->max_scan_cells, "subsample the scan NDT to at most this many cells (0: all)");
  t->add(k + "coarse_until_converged", &m->coarse_until_converged, "score at the coarse level while searching and spread out");
  t->add(k + "coarse_min_position_std", &m->coarse_min_position_std, "coarse level while the cloud's xy spread is at least this", "m");
  t->add(k + "shared_rotation_max_yaw_std", &m->shared_rotation_max_yaw_std, "below this yaw spread all particles share one rotation (0: exact)", "rad");
}

void add_roughening_and_status(Table* t, RougheningConfig* r, StatusConfig* s) {
  std::string k = "localizer.roughening.";
  t->add(k + "enabled", &r->enabled, "jitter the resampled copies while searching");
  t->add(k + "xy_fraction", &r->xy_fraction, "sigma_xy as a share of the cloud's largest xy standard deviation");
  t->add(k + "xy_min", &r->xy_min, "least sigma_xy", "m");
  t->add(k + "xy_max", &r->xy_max, "largest sigma_xy", "m");
  t->add(k + "yaw_fraction", &r->yaw_fraction, "sigma_yaw as a share of the cloud's yaw standard deviation");
  t->add(k + "yaw_min", &r->yaw_min, "least sigma_yaw", "rad");
  t->add(k + "yaw_max", &r->yaw_max, "largest sigma_yaw", "rad");
  k = "localizer.status.";
  t->add(k + "converged_position_std", &s->converged_position_std, "converged below this xy spread", "m");
  t->add(k + "converged_yaw_std", &s->converged_yaw_std, "converged below this yaw standard deviation", "rad");
  t->add(k + "min_match_fraction", &s->min_match_fraction, "a good update matches at least this share of the xy-constraining scan cells");
  t->add(k + "accept_match_fraction", &s->accept_match_fraction, "a search ends only where the estimate matches this share");
  t->add(k + "relative_match_fraction", &s->relative_match_fraction, "while tracking, bad below this share of the running match level (0: off)");
  t->add(k + "match_level_updates", &s->match_level_updates, "updates of the running match level");
  t->add(k + "lost_after_bad_updates", &s->lost_after_bad_updates, "consecutive bad updates while tracking: lost");
  t->add(k + "recovered_after_good_updates", &s->recovered_after_good_updates, "consecutive accepted updates while lost: tracking");
  t->add(k + "max_initialising_updates", &s->max_initialising_updates, "not converged after this many updates: lost");
  t->add(k + "recovery_enabled", &s->recovery_enabled, "re-seed around the anchor while lost (off: the status is a report only)");
  t->add(k + "recovery_fraction", &s->recovery_fraction, "share of the cloud re-drawn at a recovery re-seeding");
  t->add(k + "recovery_interval", &s->recovery_interval, "updates of search before a re-seeding when none was accepted");
  t->add(k + "recovery_radius_initial", &s->recovery_radius_initial, "half side of the first re-seeding square", "m");
  t->add(k + "recovery_yaw_initial", &s->recovery_yaw_initial, "half width of the first re-seeded yaw interval", "rad");
  t->add(k + "recovery_radius_growth", &s->recovery_radius_growth, "growth of the radius per re-seeding");
  t->add(k + "recovery_radius_max", &s->recovery_radius_max, "largest re-seeding radius", "m");
}

void add_refinement(Table* t, RefinementConfig* f) {
  const std::string k = "localizer.refinement.";
  t->add(k + "enabled", &f->enabled, "refine the estimate by point-to-distribution least squares");
  t->add(k + "max_iterations", &f->max_iterations, "iterations of the fit");
  t->add(k + "min_step_xy", &f->min_step_xy, "stop when a step moves less than this ...", "m");
  t->add(k + "min_step_yaw", &f->min_step_yaw, "... and turns less than this", "rad");
  t->add(k + "max_correction_xy", &f->max_correction_xy, "largest accepted distance from the mean", "m");
  t->add(k + "max_correction_yaw", &f->max_correction_yaw, "largest accepted yaw change", "rad");
  t->add(k + "prior_std_z", &f->prior_std_z, "prior standard deviation of z around the current z", "m");
  t->add(k + "max_correction_z", &f->max_correction_z, "largest z change per update", "m");
  t->add(k + "ground_height_while_lost", &f->ground_height_while_lost, "while lost, z follows the ground under the cloud's mean");
  t->add(k + "ground_search_z", &f->ground_search_z, "height window of that ground search", "m");
  t->add(k + "prior_min_std_xy", &f->prior_min_std_xy, "added in quadrature to the cloud's xy spread in the prior", "m");
  t->add(k + "prior_min_std_yaw", &f->prior_min_std_yaw, "added to the cloud's yaw spread in the prior", "rad");
  t->add(k + "max_mahalanobis", &f->max_mahalanobis, "a point whose best pair has a larger l is left out", "1");
  t->add(k + "scan_merge_factor", &f->scan_merge_factor, "fit cells of scan_merge_factor^3 scan voxels");
  t->add(k + "max_points", &f->max_points, "evenly subsampled to at most this many means (0: all)");
  t->add(k + "shift_particles", &f->shift_particles, "move every particle by the accepted correction");
  t->add(k + "scan_min_points", &f->scan_min_points, "least points of a fit cell");
}

/// Every key of the `localizer:` section (NdtMclConfig, ndt_mcl_config.h), as dotted paths.
Table table(NdtMclConfig& c) {
  Table t;
  t.set_section_doc("localizer", "NDT-MCL (localizer/include/steadymap/localizer/ndt_mcl_config.h)");
  t.add("localizer.num_particles", &c.num_particles, "particles while tracking");
  t.add("localizer.search_particles", &c.search_particles, "particles while searching (initialisation, recovery)");
  t.add("localizer.seed", &c.seed, "seed of every random stream (one per particle)");
  t.add("localizer.num_threads", &c.num_threads, "scoring threads; results do not depend on it");
  add_axis(&t, "x", &c.motion.x, "m");
  add_axis(&t, "y", &c.motion.y, "m");
  add_axis(&t, "yaw", &c.motion.yaw, "rad");
  t.add("localizer.motion.gap_translation", &c.motion.gap_translation, "a longer odometry increment is reported as a gap", "m");
  add_measurement(&t, &c.measurement);
  t.add("localizer.resampling.ess_fraction", &c.resampling.ess_fraction, "resample when ESS < ess_fraction * N");
  t.add("localizer.resampling.every_update_while_searching", &c.resampling.every_update_while_searching,
        "while searching, resample at every update (ESS-triggered otherwise)");
  add_roughening_and_status(&t, &c.roughening, &c.status);
  add_refinement(&t, &c.refinement);
  t.add("localizer.map.load_radius", &c.map.load_radius, "submaps within this xy distance of the particles are loaded", "m");
  t.add("localizer.map.max_cached_submaps", &c.map.max_cached_submaps, "submaps kept in memory");
  t.add("localizer.map.coarse_factor", &c.map.coarse_factor, "coarse level of coarse_factor^3 map cells (1: none)");
  return t;
}

/// Adds every key of the `quality:` section (LocalizeQualityConfig, localize_config.h) to t.
void add_quality_keys(Table& t, LocalizeQualityConfig& q) {
  t.set_section_doc("quality", "whether the traversal belongs to the map; --strict fails on either measure");
  t.add("quality.on_map_margin", &q.on_map_margin,
        "a position is on the map within this xy distance of a submap that holds cells", "m", in_range(0.0, 1e6));
  t.add("quality.min_on_map_share", &q.min_on_map_share,
        "--strict fails before localising when a smaller share of the positions is on the map", "1", in_range(0.0, 1.0));
  t.add("quality.point_max_mahalanobis", &q.point_max_mahalanobis,
        "a scan point matches a map Gaussian within this squared Mahalanobis distance", "1", positive<double>());
  t.add("quality.point_tolerance", &q.point_tolerance,
        "standard deviation added to every map Gaussian (Sigma + tolerance^2 I) for the match", "m", in_range(0.0, 10.0));
  t.add("quality.max_points", &q.max_points, "points per scan tested, evenly subsampled (0: all)");
  t.add("quality.min_match_fraction", &q.min_match_fraction,
        "--strict fails when the median share of the scan points that match (those on flat cells only left out) "
        "after convergence is below this", "1",
        in_range(0.0, 1.0));
}

/// Every key of a localize config file: localizer, quality, then how scans are prepared.
Table all_keys(LocalizeConfig& c) {
  Table t = table(c.mcl);
  add_quality_keys(t, c.quality);
  add_scan_config_keys(&t, &c.scans);
  return t;
}

}  // namespace

LocalizeConfig parse_localize_config(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(located(source, "line " + std::to_string(e.mark.line + 1), "not valid YAML: " + e.msg));
  }
  LocalizeConfig config;
  if (root.IsNull()) return config;
  if (!root.IsMap()) throw InputError(located(source, "top level", "expected a map of sections"));
  all_keys(config).read(root, source);
  if (const std::string error = config.mcl.validate(); !error.empty()) throw InputError(located(source, "localizer", error));
  if (const std::string error = config.scans.validate(); !error.empty()) throw InputError(located(source, "", error));
  return config;
}

LocalizeConfig load_localize_config(const std::string& path) {
  return parse_localize_config(read_config_file(path, "localize configuration"), path);
}

std::string dump_localize_config_yaml(const LocalizeConfig& config) {
  LocalizeConfig copy = config;
  return all_keys(copy).dump("steadymap localize configuration (--config): every key with its effective value.");
}

}  // namespace steadymap
