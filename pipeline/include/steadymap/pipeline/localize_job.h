#pragma once
// `steadymap localize`: NDT-MCL along one traversal in a map archive, with the paper's four
// localisation methods (Table I). The library calls live here, outside localizer/ (which links
// only formats, Eigen and HDF5): the traversal and its INS odometry come from the converters, the
// partition f_d from mapper/partition (not the NDT-OM builder), the ATE from the inspectors.
//
// Frames: the map's world frame (its georeference); the vehicle frame of the filter is the
// Velodyne frame, so the output TUM holds T_world_velodyne at each scan stamp.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "steadymap/converters/source.h"
#include "steadymap/formats/io/archive.h"
#include "steadymap/formats/core/dynamic_class.h"
#include "steadymap/pipeline/labels.h"
#include "steadymap/pipeline/localize_config.h"
#include "steadymap/pipeline/localize_method.h"
#include "steadymap/pipeline/odometry_noise.h"

namespace steadymap {

/// How the particles start around the known initial pose.
enum class LocalizeInit {
  kUniform,   ///< "uniform": ±init_extent in x and y, yaw in [0, 2π) (or ±init_yaw_extent): the paper.
  kGaussian,  ///< "gaussian": σ 1 m, 0.1 rad.
};
/// "uniform" | "gaussian"; InputError otherwise (naming --init).
LocalizeInit parse_localize_init(const std::string& name);
const char* to_string(LocalizeInit init);

struct LocalizeOptions {
  std::string map;        ///< Archive (.h5).
  std::string traversal;  ///< Sequence folder: a RobotCar traversal (velodyne_left, gps/ins.csv), a KITTI sequence or PCD scans.
  SourceOptions source;   ///< --format, and a pcd/kitti --poses FILE.tum (source.h).
  /// Odometry of a source without INS (kitti, pcd): this TUM file (T_world_sensor in the project's
  /// frames, z down, like the estimates) when set, else derived from the source's poses with
  /// odometry_noise (odometry_noise.h). A RobotCar traversal always uses its INS.
  std::string odometry;
  OdometryNoiseConfig odometry_noise;
  LocalizeMethod method = LocalizeMethod::kCombined;
  LabelSelection labels;  ///< --labels, for every method but baseline: the traversal's if present, else auto.
  std::string output;     ///< TUM file of the estimates.
  std::string config;     ///< Optional YAML (see localize_config.h).
  std::string reference;  ///< Optional TUM: initial pose and ATE. Without it the INS gives the initial pose.
  std::string extrinsics; ///< Extrinsics folder; empty: <traversal>/extrinsics, else the SDK values.
  std::size_t particles = 0;  ///< 0: the config's.
  std::size_t threads = 0;    ///< 0: the config's.
  std::uint64_t seed = 0;
  bool seed_given = false;
  LocalizeInit init = LocalizeInit::kUniform;
  double init_extent = 20.0;     ///< [m]
  /// Half width of the uniform yaw interval around the initial pose's yaw [rad]; π (default):
  /// all of [0, 2π), as in the paper.
  double init_yaw_extent = 3.141592653589793;
  std::uint64_t start_scan = 0;  ///< Index of the first usable scan localised (the start pose is taken there).
  std::uint64_t max_scans = 0;   ///< 0: all.
  std::string log;               ///< Optional CSV, one line per scan (status, spread, match, time, message).
  /// A run that did not work (LocalizeSummary::failure) writes nothing; the CLI then exits 1.
  bool strict = false;
};

struct LocalizeProgress {
  std::uint64_t scans_done = 0, scans_total = 0;
  double seconds = 0.0;
  std::string status;      ///< to_string(LocalizationStatus)
  double match_fraction = 0.0;
};

struct LocalizeSummary {
  std::uint64_t scans = 0;             ///< Scans localised (one estimate each).
  std::uint64_t scans_without_odometry = 0;  ///< Outside the INS time span: not used.
  std::uint64_t points = 0, points_kept = 0;  ///< Over all scans, before and after the method's selection.
  std::uint64_t odometry_gaps = 0;     ///< Increments between scans over 0.5 s apart in the INS.
  std::uint64_t tracking = 0, lost = 0, initializing = 0;  ///< Scans per status after their update.
  std::uint64_t lost_episodes = 0;     ///< Times the filter became lost.
  std::string final_status;            ///< After the last scan.
  double seconds = 0.0, filter_seconds = 0.0;  ///< Total, and in predict + update.
  /// In reading, deskewing, labelling and partitioning the scans, on the thread beside the filter.
  double prepare_seconds = 0.0;
  std::string init_pose_source;        ///< "reference <file>", "INS" or the odometry used.
  bool has_evaluation = false;
  double ate_rmse = 0.0, ate_rmse_converged = 0.0, convergence_time = 0.0;
  double ate_rmse_last_quarter = 0.0;  ///< Over the last 25 % of the associated poses [m].
  bool converged = false;
  std::size_t associated = 0;
  /// xy distance of the start pose to the nearest map cell [m] (distance_to_nearest_cell).
  double start_distance_to_map = 0.0;
  /// The on-map check, before localising: the traversal's positions at the localised scans
  /// (on_map_positions, from on_map_position_source: "INS", "the source's poses" or the odometry
  /// used) and the share of them within quality.on_map_margin of the map's submaps.
  std::uint64_t on_map_positions = 0;
  double on_map_share = 0.0;
  std::string on_map_position_source;
  /// The quality measure: per scan the share of the method's points that match the map at the
  /// estimate, of those not matched by flat map cells only (match_points with quality's
  /// point_max_mahalanobis, point_tolerance, max_points); its median over the scans from the first
  /// tracking one on (match_fraction_scans of them; none when no scan reached tracking).
  double match_fraction_median = 0.0;
  std::uint64_t match_fraction_scans = 0;
  LocalizeQualityConfig quality;  ///< The thresholds applied.
  /// Empty when the localisation worked; else why not: it never converged (no scan reached tracking),
  /// ended lost, started outside the map (farther than kOutsideMapDistance from every cell), the
  /// traversal is not on the map (on_map_share below quality.min_on_map_share; with `strict` the
  /// run stops there, before localising) or does not match it (match_fraction_median below
  /// quality.min_match_fraction).
  std::string failure;
  bool written = false;  ///< False when `strict` and `failure`: nothing was written.
};

/// A start farther than this from every map cell is outside the map [m] (beyond the lidar's useful range).
constexpr double kOutsideMapDistance = 30.0;

using LocalizeProgressFn = std::function<void(const LocalizeProgress&)>;

/// Of the positions (world frame, xy [m]), those within `margin` [m] (xy distance) of the xy extent
/// of a submap of `index` that holds cells (cell_count > 0).
struct OnMapCount {
  std::uint64_t positions = 0, on_map = 0;
  double share() const { return positions ? static_cast<double>(on_map) / static_cast<double>(positions) : 0.0; }
};
OnMapCount count_on_map(const std::vector<SubmapInfo>& index, const std::vector<Eigen::Vector2d>& positions_world,
                        double margin);

/// The median of `values` (the mean of the two middle ones for an even count); 0 when empty.
double median_of(std::vector<double> values);

/// The configuration a run uses: the --config file over the defaults, then --particles, --threads
/// and --seed when given. Throws InputError on a bad file.
LocalizeConfig effective_localize_config(const LocalizeOptions& options);

/// A robustness experiment, not a user option: at scan `at` (counted from start_scan) the vehicle
/// is carried ahead by `skip` scans while the odometry reports one ordinary step (0: off).
struct Kidnapping {
  std::uint64_t at = 0;
  std::uint64_t skip = 0;
};

/// Runs the whole job. The archive, the traversal's odometry and the reference are each read once.
/// Throws InputError on bad input (missing files, a traversal without ins.csv, labels missing for
/// filtered/static/combined (--labels none, or a label folder without some scan's file), an INS in
/// another UTM zone than the map).
LocalizeSummary run_localize(const LocalizeOptions& options, const LocalizeProgressFn& progress = {},
                             const Kidnapping& kidnapping = {});

/// The summary as one JSON object (`steadymap localize --json`; the keys are in CONVENTIONS §4.1).
std::string localize_summary_json(const LocalizeOptions& options, const LocalizeSummary& summary);

}  // namespace steadymap
