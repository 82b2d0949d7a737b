#pragma once
// The realism statistics of one lidar scan: how far the points reach (range histogram),
// what shape their 0.6 m cells have (linearity, planarity, scattering) and how much the scan's
// vertical planes constrain the position along the direction of travel, with all points and with
// the static points alone. Everything is in the SENSOR frame of the scan: the heading line is the
// sensor x axis (KITTI: x forward; RobotCar velodyne_left: x backward, yaw ≈ −π, see
// docs/RESULTS.md "Realism of the simulated scans"), z up or down (only |n_z| is used).
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace steadymap {

/// The class of a point for the statistic. kUnlabelled points (SemanticKITTI 0 unlabeled, 1
/// outlier, and any id outside the ranges below) count in "all" but not as static.
enum class RealismClass : std::uint8_t { kStatic = 0, kSemiStatic = 1, kDynamic = 2, kUnlabelled = 3 };

/// SemanticKITTI id (lower 16 bits of the label) → class: 40–99 static, 10–32 semi-static,
/// 252–259 dynamic, the rest unlabelled. (Unlike the partition's label table, which must put every
/// point somewhere, 0 and 1 stay out of the static set here.)
RealismClass realism_class_of_label(std::uint32_t label);

struct RealismConfig {
  double min_range = 2.0;         ///< Points closer than this to the sensor origin are dropped [m].
  double max_range = 100.0;       ///< ... and farther than this [m]; also the range histogram's end.
  double range_bin = 1.0;         ///< Range histogram bin width, bins from min_range [m].
  double cell_size = 0.6;         ///< Cell edge: cell = floor(p_sensor / cell_size) [m].
  std::size_t min_cell_points = 5;  ///< Cells with fewer points have no shape.
  int shape_bins = 20;            ///< Bins of each shape histogram on [0, 1].
  double planar_ratio = 0.5;      ///< A cell is planar when λ2 − λ3 > planar_ratio · λ1.
  double max_normal_z = 0.7;      ///< ... and near-vertical when |n_z| < max_normal_z (n: eigenvector of λ3).
  /// Frontage of a scan (needs per-point ids): a building stands beside the road when, on one side
  /// of the sensor, at least beside_min_points points in range carry SemanticKITTI id beside_label
  /// (50 building) with |x| < beside_max_along and beside_min_lateral ≤ |y| ≤ beside_max_lateral.
  /// The two sides (y > 0, y < 0) are counted separately. Streets past car parks, parks and open
  /// land have no building beside them.
  std::uint32_t beside_label = 50;
  double beside_max_along = 20.0;   ///< [m]
  double beside_min_lateral = 3.0;  ///< [m]
  double beside_max_lateral = 30.0; ///< [m]
  std::size_t beside_min_points = 100;
  /// The report also sums info_xx_by_id over the scans whose kept share is below this (the issue's
  /// 10th-percentile target): which objects the along-track information of those scans comes from.
  double low_kept_share = 0.4;
  /// Upper edges of the bins of a scan's semi-static share the report splits the kept share by
  /// (the last bin is open): < 3 %, 3–8 %, 8–15 %, ≥ 15 %. Increasing, in (0, 1).
  std::vector<double> semi_static_edges{0.03, 0.08, 0.15};
  /// Empty when valid, else the bad field and why.
  std::string validate() const;
  int range_bins() const;  ///< ceil((max_range − min_range) / range_bin)
};

/// The shape of a cell's points: covariance eigenvalues λ1 ≥ λ2 ≥ λ3 ≥ 0 and the normalised
/// features (they sum to 1); normal = unit eigenvector of λ3, in the points' frame.
struct CellShape {
  double lambda1 = 0, lambda2 = 0, lambda3 = 0;
  double linearity = 0;   ///< (λ1 − λ2) / λ1
  double planarity = 0;   ///< (λ2 − λ3) / λ1
  double scattering = 0;  ///< λ3 / λ1
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  bool valid = false;     ///< λ1 > 0 (at least two distinct points)
};
/// The shape of `points` (any frame; the covariance is taken about their mean, in double).
CellShape cell_shape(const std::vector<Eigen::Vector3d>& points);

/// The statistics of one scan. Histograms hold counts (points for ranges, cells for shapes; each
/// cell weighs 1) so that scans pool by adding them.
struct ScanRealism {
  std::size_t points = 0;           ///< in the scan
  std::size_t points_in_range = 0;  ///< with min_range ≤ |p| ≤ max_range
  std::vector<double> range_counts;  ///< range_bins() bins of range_bin from min_range
  std::vector<double> linearity_counts, planarity_counts, scattering_counts;  ///< shape_bins each, per cell
  std::size_t cells = 0;            ///< cells with ≥ min_cell_points and a valid shape
  std::size_t planar_vertical_cells = 0;
  /// Σ n_points · n_h n_hᵀ over the planar near-vertical cells of all points in range (sensor
  /// frame x, y; n_h = normalised (n_x, n_y)); (0, 0) is the along-track entry.
  Eigen::Matrix2d info_all = Eigen::Matrix2d::Zero();
  /// The same with the cells rebuilt from the static points alone (zero without classes).
  Eigen::Matrix2d info_static = Eigen::Matrix2d::Zero();
  bool has_classes = false;
  std::size_t semi_static_points = 0;  ///< in range, class kSemiStatic
  bool has_ids = false;                ///< per-point SemanticKITTI ids were given
  /// Points of beside_label in the band beside the sensor, the larger of the two sides' counts.
  std::size_t beside_points = 0;
  bool building_beside = false;        ///< has_ids and beside_points ≥ beside_min_points
  /// info_all(0, 0) split by the majority SemanticKITTI id of each counted cell (ties: the smaller
  /// id), ascending ids; empty without ids. Its values add up to info_all(0, 0).
  std::vector<std::pair<std::uint32_t, double>> info_xx_by_id;

  /// info_static(0,0) / info_all(0,0): the share of along-track information kept by the static
  /// points; NaN without classes or when info_all(0,0) is 0. May exceed 1 (cells of static points
  /// alone can be planar where the mixed cell was not).
  double kept_share() const;
  /// info_all(0,0) / info_all(1,1); NaN when info_all(1,1) is 0.
  double along_across() const;
  /// semi_static_points / points_in_range; NaN without classes or points.
  double semi_static_share() const;
};

/// The bin of a semi-static share among `edges` (bin i holds edges[i−1] ≤ share < edges[i]; the last
/// bin is open); −1 for NaN (a scan without classes).
int semi_static_bin(double share, const std::vector<double>& edges);

/// The statistics of one scan; `classes` and `ids` (SemanticKITTI ids, for the frontage) are each
/// empty or have one entry per point.
ScanRealism scan_realism(const std::vector<Eigen::Vector3f>& points_sensor, const std::vector<RealismClass>& classes,
                         const RealismConfig& config = {}, const std::vector<std::uint32_t>& ids = {});

/// The information matrix Σ n_points · n_h n_hᵀ of the planar near-vertical cells of `points`
/// (sensor frame), the step scan_realism does for all points and for the static ones.
Eigen::Matrix2d along_track_information(const std::vector<Eigen::Vector3f>& points_sensor, const RealismConfig& config = {});

/// Jensen–Shannon divergence in bits (log2) of two histograms of counts of the same size, each
/// normalised to sum 1 first: 0 for equal shapes, 1 for disjoint supports. Throws
/// std::invalid_argument on different sizes, a negative or non-finite count, or an empty histogram.
double js_divergence_bits(const std::vector<double>& p, const std::vector<double>& q);

}  // namespace steadymap
