#pragma once
// Configuration of the NDT-MCL localizer (Saarinen et al. 2013; paper §V, Tables I–II; CONVENTIONS §4).
// Every field has a default and a unit. NdtMclConfig::validate names the first bad field.
#include <cstddef>
#include <cstdint>
#include <string>

namespace steadymap {

/// Motion model σ_axis = trans_coeff · |Δt| + yaw_coeff · |Δψ| + offset, for the axes x, y, ψ of the
/// odometry increment in the robot frame. The paper's Table II lists, per axis, a "translation"
/// column (m) and a "ψ" column (rad); this library reads row `axis` of the table as
/// (trans_coeff, yaw_coeff): σ_x = 0.100·|Δt| + 0.05·|Δψ|, σ_y = 0.050·|Δt| + 0.05·|Δψ|,
/// σ_ψ = 0.001·|Δt| + 0.05·|Δψ|, with |Δt| the length of the increment's translation [m] and |Δψ|
/// the absolute yaw of the increment [rad]. The coefficients scale standard deviations (as the
/// reference ndt_mcl code uses them), although the table's heading says "variance". Table II's rows
/// for z, roll and pitch are unused: those axes are not part of the state.
struct MotionAxisNoise {
  double trans_coeff = 0.0;  ///< σ per metre travelled [m/m for x, y; rad/m for ψ].
  double yaw_coeff = 0.0;    ///< σ per radian turned [m/rad for x, y; rad/rad for ψ].
  double offset = 0.0;       ///< σ added at every prediction, also when standing still [m or rad].
};

struct MotionModelConfig {
  MotionAxisNoise x{0.100, 0.05, 0.005};    ///< Forward axis of the robot frame (Table II row x).
  MotionAxisNoise y{0.050, 0.05, 0.005};    ///< Lateral axis of the robot frame (Table II row y).
  MotionAxisNoise yaw{0.001, 0.05, 0.001};  ///< Heading (Table II row ψ).
  double gap_translation = 10.0;  ///< An increment longer than this is reported as an odometry gap [m].
};

/// How a particle's fit to the scan becomes a weight.
enum class ScoreModel {
  kD2dNdtMcl,       ///< NDT-MCL: score = 1 + Σ (d3 + d4·exp(−d2·l/2)), weight ×= score (CONVENTIONS §4).
  kNormalizedLogLik ///< log weight += β · mean over scan cells of −½·min(l, l_max); unmatched: −½·l_max.
};

enum class MapNeighbours {
  kContaining,  ///< Only the map cell that contains T·m (the reference implementation).
  kFaces,       ///< That cell and its 6 face neighbours; every matched pair contributes.
};

struct MeasurementConfig {
  ScoreModel model = ScoreModel::kD2dNdtMcl;
  MapNeighbours neighbours = MapNeighbours::kContaining;
  double d2 = 0.05;            ///< Width of the D2D term exp(−d2·l/2) (D2D registration's d2).
  double d3 = 0.1;             ///< Constant per matched pair in the D2D score.
  double d4 = 0.9;             ///< Weight of the Gaussian term in the D2D score.
  double loglik_scale = 10.0;  ///< β of kNormalizedLogLik: effective number of independent cells.
  double loglik_max_mahalanobis = 9.0;  ///< l_max of kNormalizedLogLik (squared Mahalanobis cap).
  double inlier_mahalanobis = 9.0;  ///< A pair with l below this counts as an inlier (status: match fraction).
  std::uint32_t scan_min_points = 5;  ///< Scan cells with fewer points get no Gaussian.
  double scan_min_eigen_ratio = 0.01; ///< Eigenvalue floor ratio of scan cell covariances.
  std::size_t max_scan_cells = 150;   ///< Subsample the scan NDT to at most this many cells (0: all).
  /// When the cloud's yaw standard deviation is below this, every particle rotates the scan
  /// covariances by the cloud's mean yaw (the means still by its own), so that (Σ_map + R·C·Rᵀ)⁻¹
  /// is computed once per map cell hit instead of once per particle [rad]; 0: always exact.
  double shared_rotation_max_yaw_std = 0.02;
  /// While initialising or lost and the cloud's xy spread is at least coarse_min_position_std, score
  /// scan and map at the map view's coarse level (wider basin, fewer cells); otherwise at the
  /// map's resolution.
  /// false: always the map's resolution (the paper's NDT-MCL).
  bool coarse_until_converged = true;
  /// The coarse level is used while the cloud's xy spread (√λmax) is at least this; below it the
  /// coarse cells (4 × 0.6 m = 2.4 m at the default maps) no longer tell the particles apart, so
  /// the search goes on at the map's resolution [m].
  double coarse_min_position_std = 2.5;
};

/// Effective-sample-size triggered systematic resampling.
struct ResamplingConfig {
  double ess_fraction = 0.5;  ///< Resample when ESS < ess_fraction · N.
};

/// While initialising or lost, every update resamples; while the cloud is also spread out (scored
/// at the coarse level) the copies are jittered (roughening, Gordon et al. 1993), so that the cloud
/// searches the likelihood instead of freezing on its first draws:
/// σ_xy = clamp(xy_fraction · √λmax(Σ_xy), xy_min, xy_max) and σ_ψ = clamp(yaw_fraction · σ_ψ,cloud,
/// yaw_min, yaw_max), from the cloud's own spread. Not applied while tracking.
struct RougheningConfig {
  bool enabled = true;
  double xy_fraction = 0.05;  ///< Of the cloud's largest xy standard deviation.
  double xy_min = 0.1;        ///< [m]
  double xy_max = 1.0;        ///< [m]
  double yaw_fraction = 0.5;  ///< Of the cloud's yaw standard deviation.
  double yaw_min = 0.01;      ///< [rad]
  double yaw_max = 0.1;       ///< [rad]
};

/// When the filter counts as converged, tracking or lost, and how it recovers.
struct StatusConfig {
  double converged_position_std = 1.5;  ///< √λmax of the xy covariance below this: converged [m].
  double converged_yaw_std = 0.15;      ///< Yaw standard deviation below this: converged [rad].
  /// A good update: the estimate (weighted mean) has an inlier (l < inlier_mahalanobis) map match
  /// at the map's resolution for at least this share of the scan cells that constrain x, y (the
  /// horizontal ones, e.g. the road, match anywhere and are left out).
  double min_match_fraction = 0.2;
  /// A search (initialising, lost) ends only where the estimate matches at least this share: at
  /// the true pose 60–100 % of the cells match, at the wrong places a self-similar street offers
  /// (1–10 m along it) 20–50 %, which would pass min_match_fraction.
  double accept_match_fraction = 0.5;
  /// While tracking, an update is also bad when it matches less than this share of the running
  /// mean of the good updates' match (over ~match_level_updates), clamped to [min_match_fraction,
  /// accept_match_fraction]: a kidnapped filter on a self-similar street keeps matching 20–30 %
  /// where it matched 80–90 %. The mean starts at 0 (about 30 good updates at 0.85 lift the bar
  /// above min_match_fraction). 0: only min_match_fraction.
  double relative_match_fraction = 0.5;
  std::size_t match_level_updates = 50;
  std::size_t lost_after_bad_updates = 30;  ///< Consecutive bad updates while tracking → lost (1.5 s at 20 Hz).
  std::size_t recovered_after_good_updates = 3;  ///< Consecutive accepted updates while lost → tracking.
  std::size_t max_initialising_updates = 400;    ///< Not converged after this many updates → lost.
  /// Recovery (expanding re-seeding): on becoming lost, and again whenever the lost cloud has
  /// converged on a place that is not accepted (lost_after_bad_updates such updates) or has
  /// searched recovery_interval updates without an accepted pose, the cloud grows to
  /// search_particles (copies by weight) and this share of it is re-drawn uniformly in a square of
  /// half side r around the last accepted tracking estimate moved on by the odometry since (the
  /// cloud's mean if there was none), yaw within ±recovery_yaw_initial·growth^round of its yaw; r
  /// starts at recovery_radius_initial and grows by recovery_radius_growth each time, up to
  /// recovery_radius_max. Between re-seedings the cloud searches as when initialising.
  double recovery_fraction = 0.3;
  std::size_t recovery_interval = 150;   ///< Updates of search (7.5 s at 20 Hz) before a re-seeding when none was accepted.
  double recovery_radius_initial = 5.0;  ///< [m]
  double recovery_radius_growth = 2.0;
  double recovery_radius_max = 20.0;     ///< [m] (the paper's initialisation extent)
  /// Half width of the re-seeded yaw interval in the first round [rad]; it grows by
  /// recovery_radius_growth with r, up to π.
  double recovery_yaw_initial = 0.785398;  // π/4: ±π/4, ±π/2, ±π at r = 5, 10, 20 m
};

/// Local refinement of the estimate (localizer/src/pose_refinement.h), after the particles are
/// scored and before the status is judged: while tracking where the scan matches at the mean
/// (min_match_fraction), and during a search once the cloud has converged (the fitted pose is
/// then the hypothesis judged against accept_match_fraction). Starting at the particles' weighted mean, iteratively
/// reweighted least squares of point-to-distribution pairs (the scan's coarse voxel means against
/// the map's Gaussians at its resolution, each pair weighted by exp(−d2·l/2)), with the cloud's
/// covariance as a prior. An accepted fit is the reported pose and, with shift_particles, the
/// whole cloud is moved rigidly onto it. A fit beyond the correction limits, without pairs, or one
/// that lowers the filter's own score of the scan (D2D or log-likelihood, as configured) is
/// rejected and the mean is reported. enabled = false: the paper's plain NDT-MCL.
struct RefinementConfig {
  bool enabled = true;
  std::size_t max_iterations = 10;
  double min_step_xy = 1e-3;          ///< Stop when a step moves less than this [m] ...
  double min_step_yaw = 1e-4;         ///< ... and turns less than this [rad].
  double max_correction_xy = 1.0;     ///< Largest accepted distance from the mean [m].
  double max_correction_yaw = 0.1;    ///< Largest accepted yaw change [rad].
  /// The fit also corrects the vehicle's z, which the odometry integrates (and which a
  /// kidnapping, a GPS jump or INS drift leaves wrong), from flat map cells only (ground, roofs;
  /// a wall cell's z spread is cut by the cell): its prior standard deviation around the current
  /// z [m] and the largest change per update [m] (a larger one is applied in steps). The
  /// correction is kept (added to the vehicle's z) only while tracking; during a search it serves
  /// the judgement of that update.
  double prior_std_z = 0.5;
  double max_correction_z = 0.5;
  /// While lost, before each update the vehicle's z follows the ground
  /// under the cloud's mean: the median height offset of the scan's horizontal cells to the flat
  /// map cells in their columns within ±ground_search_z (localizer/src/pose_refinement.h), at most
  /// max_correction_z per update. x, y are metres off then, but the ground is locally flat, and
  /// without it the odometry's z drifts while lost until no scan cell matches. Independent of
  /// `enabled` (set this false too for the paper's plain NDT-MCL).
  bool ground_height_while_lost = true;
  double ground_search_z = 1.5;  ///< [m]
  double prior_min_std_xy = 0.05;     ///< Added (in quadrature) to the cloud's xy spread in the prior [m].
  double prior_min_std_yaw = 0.005;   ///< Added to the cloud's yaw spread in the prior [rad].
  double max_mahalanobis = 25.0;      ///< A point whose best pair has a larger l is left out (5σ) [1].
  /// The scan for the fit: the point means of cells of scan_merge_factor³ scan voxels (at 0.6 m
  /// maps: 1.2 m) with at least scan_min_points points, each paired with the map's Gaussians
  /// (point to distribution, as PCL NDT pairs its voxel-filtered points).
  int scan_merge_factor = 2;
  std::uint32_t scan_min_points = 2;
  std::size_t max_points = 400;  ///< Evenly subsampled to at most this many means (0: all).
  /// Shift every particle by the accepted correction, so that the cloud follows the fit where its
  /// own weighting cannot (few scan cells match); false: only the reported estimate is refined.
  bool shift_particles = true;
};

/// Lazy map loading around the particles.
struct MapViewConfig {
  double load_radius = 100.0;            ///< Submaps within this xy distance of the particles are loaded [m].
  std::size_t max_cached_submaps = 16;   ///< At most this many submaps are kept in memory.
  /// A coarse level of coarse_factor³ map cells (exact merge of their statistics) is kept beside
  /// the map's own resolution; 1: none.
  int coarse_factor = 4;
};

struct NdtMclConfig {
  std::size_t num_particles = 500;  ///< Particles while tracking (the paper's references use 100–500).
  /// Particles while searching: a uniform initialisation draws max(num_particles, search_particles),
  /// and so does each recovery re-seeding; once tracking, the next resampling brings the cloud back
  /// to num_particles. A ±20 m × 2π search with 500 particles leaves no particle in the ~1 m,
  /// ~10° basin of the true pose, and its wrong modes 1–3 m along self-similar streets win.
  std::size_t search_particles = 5000;
  std::uint64_t seed = 1;           ///< Seed of every random stream (one stream per particle).
  std::size_t num_threads = 2;      ///< Worker threads for scoring; results do not depend on it.
  MotionModelConfig motion;
  MeasurementConfig measurement;
  ResamplingConfig resampling;
  RougheningConfig roughening;
  StatusConfig status;
  RefinementConfig refinement;
  MapViewConfig map;

  /// Empty when every field is in range, else "<field>: expected <what>, found <value>" for the first bad one.
  std::string validate() const;
};

/// Uniform initialisation: the paper's ±20 m in x, y and [0, 2π) in yaw around a known pose.
struct UniformInit {
  double half_extent = 20.0;  ///< Half side of the xy square around the pose [m].
  double yaw_min = 0.0;       ///< Yaw interval start [rad, world].
  double yaw_max = 6.283185307179586;  ///< Yaw interval end (exclusive) [rad, world].
};

/// Gaussian initialisation around a pose.
struct GaussianInit {
  double sigma_xy = 1.0;   ///< Standard deviation in x and y [m].
  double sigma_yaw = 0.1;  ///< Standard deviation of yaw [rad].
};

}  // namespace steadymap
