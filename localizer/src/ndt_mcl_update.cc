// NdtMcl: the measurement update, ESS-triggered systematic resampling and recovery when lost.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <Eigen/Eigenvalues>

#include "ndt_mcl_state.h"
#include "pose_refinement.h"
#include "rng.h"

namespace steadymap {
namespace {

std::string describe_unusable_scan(const ScanNdtStats& st, std::uint32_t min_points) {
  if (st.points == 0) return "empty scan: weights unchanged";
  std::string m = "scan of " + std::to_string(st.points) + " points has no cell with >= " + std::to_string(min_points) +
                  " points";
  if (st.points_non_finite > 0) m += " (" + std::to_string(st.points_non_finite) + " non-finite points)";
  return m + ": weights unchanged";
}

Eigen::AlignedBox2d particle_box(const internal::Particles& p) {
  Eigen::AlignedBox2d box;
  for (std::size_t i = 0; i < p.size(); ++i) box.extend(Eigen::Vector2d(p.x[i], p.y[i]));
  return box;
}

/// √λmax of the xy block: the standard deviation along the cloud's longest axis [m].
double largest_xy_std(const Eigen::Matrix3d& cov) {
  const double lambda_max = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(cov.topLeftCorner<2, 2>()).eigenvalues()[1];
  return std::sqrt(std::max(lambda_max, 0.0));
}

bool is_converged(const Eigen::Matrix3d& cov, const StatusConfig& c) {
  return largest_xy_std(cov) < c.converged_position_std && std::sqrt(cov(2, 2)) < c.converged_yaw_std;
}

/// The cells that constrain x, y: all but the horizontal ones, unless fewer than 10 would remain.
std::vector<ScanCell> informative_cells(const std::vector<ScanCell>& cells) {
  std::vector<ScanCell> out;
  for (const ScanCell& c : cells) {
    if (!c.horizontal) out.push_back(c);
  }
  return out.size() >= 10 ? out : cells;
}

/// Share of the given scan cells with an inlier match at the map's resolution for the estimate (weighted mean).
double estimate_match(const Pose2& estimate, const std::vector<internal::PreparedScanCell>& fine_scan,
                      const internal::MeasurementModel& fine) {
  const std::uint32_t inliers = fine.score(estimate.x, estimate.y, estimate.yaw, fine_scan).inliers;
  return static_cast<double>(inliers) / static_cast<double>(fine_scan.size());
}

std::string percent(double f) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f%%", 100.0 * f);
  return buf;
}

}  // namespace

LocalizationResult NdtMcl::update(const std::vector<Eigen::Vector3f>& points_vehicle) {
  const Eigen::Map<const Eigen::Matrix3Xf> m(points_vehicle.empty() ? nullptr : points_vehicle.front().data(), 3,
                                             static_cast<Eigen::Index>(points_vehicle.size()));
  return update(m);
}

LocalizationResult NdtMcl::update(const Eigen::Ref<const Eigen::Matrix3Xf>& points_vehicle) {
  State& s = *state_;
  s.resampled = false;
  s.scratch.reset();
  if (s.phase.status() == LocalizationStatus::kUninitialized) {
    s.message = "update before initialisation: ignored";
    return estimate();
  }
  internal::UpdateScratch& u = s.scratch;
  u.used_coarse = use_coarse_level();
  const std::vector<ScanCell>& cells = scan_builder_.build(points_vehicle, config_.measurement.max_scan_cells, &scan_stats_);
  if (cells.empty()) {
    s.message = describe_unusable_scan(scan_stats_, config_.measurement.scan_min_points);
    return estimate();
  }
  const MapPrepareStats map_stats = map_->prepare(particle_box(s.particles));
  const std::string ground = follow_ground(cells);
  u.fine_scan = internal::prepare_scan(cells, s.attitude);
  u.match_scan = internal::prepare_scan(informative_cells(cells), s.attitude);
  if (u.used_coarse) {
    ScanNdtStats coarse_stats;
    u.coarse_scan = internal::prepare_scan(
        coarse_scan_builder_.build(points_vehicle, config_.measurement.max_scan_cells, &coarse_stats), s.attitude);
  }
  score_particles(u.used_coarse ? u.coarse_scan : u.fine_scan);
  // The fit first, so that the status judges the scan's match at the refined pose: a search's
  // converged cloud is still ~0.1 m and ~1° off, which at 30 m range loses half the matches.
  const std::string refinement = refine_estimate();
  update_status(map_stats);
  s.message += ground + refinement;
  resample_if_needed();
  if (s.phase.status() == LocalizationStatus::kLost && config_.status.recovery_enabled) recover();
  return estimate();
}

std::string NdtMcl::follow_ground(const std::vector<ScanCell>& cells) {
  State& s = *state_;
  const RefinementConfig& c = config_.refinement;
  // Only while lost: an initialisation takes z from the given pose, and following the ground under
  // a cloud spread over ±20 m adds noise to a z that is right.
  if (!c.ground_height_while_lost || s.phase.status() != LocalizationStatus::kLost) return "";
  std::vector<ScanCell> horizontal;
  for (const ScanCell& cell : cells) {
    if (cell.horizontal) horizontal.push_back(cell);
  }
  Pose2 mean;
  Eigen::Matrix3d cov;
  internal::weighted_estimate(s.particles, &mean, &cov);
  const double dz = internal::ground_height_offset(mean, internal::prepare_scan(horizontal, s.attitude), *map_,
                                                   c.ground_search_z);
  if (!std::isfinite(dz)) return "";
  const double step = std::clamp(dz, -c.max_correction_z, c.max_correction_z);
  if (step == 0.0) return "";
  s.attitude.z += step;
  char buf[48];
  std::snprintf(buf, sizeof buf, "; ground z %+.3f m", step);
  return buf;
}

std::string NdtMcl::refine_estimate() {
  State& s = *state_;
  internal::UpdateScratch& u = s.scratch;
  u.refined.reset();
  const RefinementConfig& c = config_.refinement;
  if (!c.enabled) return "";
  Pose2 mean;
  Eigen::Matrix3d cov;
  internal::weighted_estimate(s.particles, &mean, &cov);
  // While tracking, only where the scan matches at the mean: a fit to scans that do not (a
  // kidnapping, an unmapped street) would hold the cloud in place while the filter should notice.
  // While searching, once the cloud has converged: the fitted pose is the hypothesis to be judged.
  const bool tracking = s.phase.status() == LocalizationStatus::kTracking &&
                        estimate_match(mean, u.match_scan, s.fine) >= config_.status.min_match_fraction;
  const bool searching = s.phase.searching() && is_converged(cov, config_.status);
  if (!tracking && !searching) return "";
  // The fine scan builder still holds this scan's voxels (the coarse level, when used, has its own builder).
  const std::vector<Eigen::Vector3d> points =
      internal::prepare_points(scan_builder_.merged_means(c.scan_merge_factor, c.scan_min_points), s.attitude, c.max_points);
  const internal::RefinedPose r = internal::refine_pose(mean, cov, points, u.fine_scan, *map_,
                                                        config_.measurement, c, s.fine, &s.pool);
  if (r.accepted) u.refined = r.pose;
  u.pending_dz = r.accepted ? r.dz : 0.0;
  if (r.accepted) {
    // The vehicle's z: this scan's cells (judged next) follow the fit; the attitude keeps it when
    // the status is judged (update_status).
    for (auto* scan : {&u.fine_scan, &u.match_scan}) {
      for (internal::PreparedScanCell& cell : *scan) cell.az += r.dz;
    }
  }
  if (r.accepted && c.shift_particles) {
    // Rigidly about the mean: the cloud keeps its shape, its mean becomes the refined pose.
    internal::Particles& p = s.particles;
    const double dyaw = wrap_angle(r.pose.yaw - mean.yaw), cy = std::cos(dyaw), sy = std::sin(dyaw);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double dx = p.x[i] - mean.x, dy = p.y[i] - mean.y;
      p.x[i] = r.pose.x + cy * dx - sy * dy;
      p.y[i] = r.pose.y + sy * dx + cy * dy;
      p.yaw[i] = wrap_angle(p.yaw[i] + dyaw);
    }
  }
  char buf[128];
  if (r.accepted) {
    std::snprintf(buf, sizeof buf, "; refined by %.3f m, %.2f deg, z %+.3f m (%zu iterations, %zu pairs)",
                  std::hypot(r.pose.x - mean.x, r.pose.y - mean.y), wrap_angle(r.pose.yaw - mean.yaw) * 57.29577951308232,
                  r.dz, r.iterations, r.pairs);
  } else {
    std::snprintf(buf, sizeof buf, "; refinement rejected (%s)", r.why);
  }
  return buf;
}

void NdtMcl::update_status(const MapPrepareStats& map_stats) {
  State& s = *state_;
  Pose2 mean;
  Eigen::Matrix3d cov;
  internal::weighted_estimate(s.particles, &mean, &cov);
  internal::UpdateScratch& u = s.scratch;
  const Pose2 estimate = u.refined.value_or(mean);  // the reported pose (the same when the cloud was shifted)
  s.match_fraction = estimate_match(estimate, u.match_scan, s.fine);
  // The fit's height correction is kept only while tracking: during a search, the fits on wrong
  // places would walk z away with them (measured: fewer kidnappings recovered on tiny).
  if (s.phase.status() == LocalizationStatus::kTracking) s.attitude.z += u.pending_dz;
  u.pending_dz = 0.0;
  std::string why;
  s.phase.on_update(s.match_fraction, is_converged(cov, config_.status), estimate, &why);
  s.message = why + " (match " + percent(s.match_fraction) + " of " + std::to_string(u.match_scan.size()) + " cells" +
              (u.used_coarse ? "; scored on " + std::to_string(u.coarse_scan.size()) + " coarse cells)" : ")");
  if (map_->resident_cells() == 0) {
    s.message += "; no map cells within " + std::to_string(static_cast<int>(map_->config().load_radius)) +
                 " m of the particles";
  }
  if (map_stats.truncated) {
    s.message += "; " + std::to_string(map_stats.wanted) + " submaps in reach, cache holds " +
                 std::to_string(map_->config().max_cached_submaps);
  }
}

// The coarse level while the cloud is spread out in position (initialising or lost, and the xy
// spread at least coarse_min_position_std); the map's resolution once it has contracted, so that it
// can refine there (yaw included) and be judged there.
bool NdtMcl::use_coarse_level() const {
  const State& s = *state_;
  if (!config_.measurement.coarse_until_converged || !(map_->coarse_voxel_size() > map_->voxel_size())) return false;
  if (!s.phase.searching()) return false;
  Pose2 mean;
  Eigen::Matrix3d cov;
  internal::weighted_estimate(s.particles, &mean, &cov);
  return largest_xy_std(cov) >= config_.measurement.coarse_min_position_std;
}

void NdtMcl::score_particles(const std::vector<internal::PreparedScanCell>& scan) {
  State& s = *state_;
  internal::Particles& p = s.particles;
  std::vector<internal::ParticleFit>& fits = s.scratch.fits;
  fits.assign(p.size(), internal::ParticleFit{});
  const internal::MeasurementModel& model = s.scratch.used_coarse ? s.coarse : s.fine;
  Pose2 mean;
  Eigen::Matrix3d cov;
  internal::weighted_estimate(p, &mean, &cov);
  const double covariance_yaw = std::sqrt(cov(2, 2)) < config_.measurement.shared_rotation_max_yaw_std
                                    ? mean.yaw
                                    : std::numeric_limits<double>::quiet_NaN();
  s.pool.run(p.size(), [&](std::size_t begin, std::size_t end) {
    model.score(&p.x[begin], &p.y[begin], &p.yaw[begin], end - begin, scan, &fits[begin], covariance_yaw);
  });
  for (std::size_t i = 0; i < p.size(); ++i) p.log_w[i] += fits[i].log_weight_increment;  // fixed order
  s.ess = internal::normalise_weights(&p);
  s.scan_cells = scan.size();
  ++s.updates;
}

void NdtMcl::resample_if_needed() {
  State& s = *state_;
  const bool searching = s.phase.searching();
  const bool search_resample = searching && config_.resampling.every_update_while_searching;
  // A search's larger cloud shrinks to num_particles at the first update after it converged.
  const bool shrink = !searching && s.particles.size() > config_.num_particles;
  if (!search_resample && !shrink && s.ess >= config_.resampling.ess_fraction * static_cast<double>(s.particles.size())) return;
  internal::StreamRng rng(config_.seed, internal::RngPurpose::kResample, 0, s.streams.resamplings);
  const std::size_t count = searching ? s.particles.size() : config_.num_particles;
  internal::apply_resampling(internal::systematic_resample(s.particles.w, rng.uniform(), count), &s.particles);
  s.ess = std::min(s.ess, static_cast<double>(count));  // the update's ESS, bounded by the new cloud's size
  s.resampled = true;
  if (searching && s.scratch.used_coarse) roughen();
  ++s.streams.resamplings;
}

void NdtMcl::roughen() {
  State& s = *state_;
  const RougheningConfig& c = config_.roughening;
  if (!c.enabled) return;
  internal::Particles& p = s.particles;
  Pose2 mean;
  Eigen::Matrix3d cov;
  internal::weighted_estimate(p, &mean, &cov);
  const double sigma_xy = std::clamp(c.xy_fraction * largest_xy_std(cov), c.xy_min, c.xy_max);
  const double sigma_yaw = std::clamp(c.yaw_fraction * std::sqrt(cov(2, 2)), c.yaw_min, c.yaw_max);
  for (std::size_t i = 0; i < p.size(); ++i) {
    internal::StreamRng rng(config_.seed, internal::RngPurpose::kRoughen, i, s.streams.resamplings);
    p.x[i] += sigma_xy * rng.normal();
    p.y[i] += sigma_xy * rng.normal();
    p.yaw[i] = wrap_angle(p.yaw[i] + sigma_yaw * rng.normal());
  }
}

// Expanding re-seeding (cf. mcl_3dl's expansion resetting); see StatusConfig for the rule.
void NdtMcl::recover() {
  State& s = *state_;
  const StatusConfig& c = config_.status;
  Pose2 centre;
  Eigen::Matrix3d cov;
  internal::weighted_estimate(s.particles, &centre, &cov);
  const bool accepted = is_converged(cov, c) && s.match_fraction >= c.accept_match_fraction;
  if (!s.phase.reseed_due(s.updates, accepted)) return;
  const Pose2 anchor = s.phase.anchor().value_or(centre);
  const internal::ReseedExtent extent = s.phase.reseed(s.updates);
  const double r = extent.half_side, yaw_half = extent.yaw_half_width;
  internal::Particles& p = s.particles;
  const std::size_t search_n = internal::search_particle_count(config_);
  if (p.size() < search_n) {  // grow to a search's size by copies, in proportion to the weights
    internal::StreamRng rng(config_.seed, internal::RngPurpose::kResample, 0, s.streams.resamplings++);
    internal::apply_resampling(internal::systematic_resample(p.w, rng.uniform(), search_n), &p);
  }
  std::size_t reseeded = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double f = c.recovery_fraction;  // slots where ⌊(i+1)·f⌋ steps up: spread evenly
    if (std::floor(static_cast<double>(i + 1) * f) == std::floor(static_cast<double>(i) * f)) continue;
    internal::StreamRng rng(config_.seed, internal::RngPurpose::kRecovery, i, s.streams.reseedings);
    p.x[i] = anchor.x + rng.uniform(-r, r);
    p.y[i] = anchor.y + rng.uniform(-r, r);
    p.yaw[i] = wrap_angle(anchor.yaw + rng.uniform(-yaw_half, yaw_half));
    ++reseeded;
  }
  p.set_uniform_weights();
  s.ess = static_cast<double>(p.size());
  s.scratch.refined.reset();  // the cloud is no longer the one that was fitted
  ++s.streams.reseedings;
  char buf[160];
  std::snprintf(buf, sizeof buf, "; re-seeded %zu particles within ±%.1f m of (%.1f, %.1f)", reseeded, r, anchor.x, anchor.y);
  s.message += buf;
}

}  // namespace steadymap
