#pragma once
// The realism report (`steadymap realism`): the statistics of realism.h over real and
// simulated data sets of the same sensor, summarised per data set, and the Jensen–Shannon
// divergence (bits) of every simulated set's pooled histograms to every real set's.
//
// A data set is a folder, recognised by its layout:
//   RobotCar traversal  <dir>/velodyne_left/<stamp>.bin|.png (listed by velodyne_left.timestamps
//                       when present); classes from truth/velodyne_left/<stamp>.truth (a simulated
//                       traversal, the TRUTH classes), else velodyne_left_labels/<stamp>.label, else none;
//   SemanticKITTI       <dir>/velodyne/*.bin + <dir>/labels/*.label, <dir> = .../velodyne with
//                       ../labels, or <dir>/*.bin with *.label beside; labels optional (all or none).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "steadymap/inspectors/realism.h"
#include "steadymap/inspectors/realism_gt.h"

namespace steadymap {

/// The scans of one folder, found but not read.
struct RealismDataSet {
  std::string name;          ///< the folder's base name
  std::string dir;
  std::string layout;        ///< "robotcar" | "semantickitti"
  std::string class_source;  ///< "truth" | "labels" | "none"
  std::vector<std::string> scan_paths;   ///< in scan order (stamp or file name)
  std::vector<std::string> class_paths;  ///< one per scan (.truth or .label), empty without classes
};

/// Recognises `dir`. Throws InputError naming the folder or file: a missing folder, no scans, a
/// .label count that differs from the scan count, a missing listed scan.
RealismDataSet open_realism_data_set(const std::string& dir);

/// Scan k of the set: points in the sensor frame, one class per point and, when `ids` is given, one
/// SemanticKITTI id per point (the truth's id or the label's lower 16 bits); both empty without
/// classes. Throws InputError naming the file (bad scan, label or truth count ≠ point count, ...).
void read_realism_scan(const RealismDataSet& set, std::size_t k, std::vector<Eigen::Vector3f>* points_sensor,
                       std::vector<RealismClass>* classes, std::vector<std::uint32_t>* ids = nullptr);

struct RealismOptions {
  std::vector<std::string> real_dirs;  ///< real data sets
  std::vector<std::string> sim_dirs;   ///< simulated traversals
  std::size_t sim_every = 12;   ///< every Nth scan of a simulated set (scans 0, N, 2N, …)
  std::size_t real_every = 1;   ///< every Nth scan of a real set
  std::size_t max_scans = 0;    ///< at most this many scans per set after the stride (0 = all)
  int threads = 0;              ///< scans processed at once; 0 = the hardware's count. Results do not depend on it.
  /// Ground truths alone (folders with gt/radar_odometry.csv, no scans needed): real ones, and
  /// simulated traversals (compared with their truth/). Every RobotCar set of real_dirs and
  /// sim_dirs with a gt/radar_odometry.csv is added to these as well.
  std::vector<std::string> gt_real_dirs, gt_sim_dirs;
  RealismConfig config;
  GroundTruthRealismConfig gt_config;
  std::string validate() const;  ///< empty when valid, else the bad field
};

/// The histograms of a set: the per-scan counts added in scan order.
struct RealismHistograms {
  std::vector<double> range, linearity, planarity, scattering;
};

/// Kept share over a subset of a set's scans (where it is defined); NaN when there are none.
struct KeptSummary {
  double median = 0, p10 = 0, p90 = 0;
  std::size_t scans = 0;
};

struct DataSetRealism {
  RealismDataSet input;
  std::string role;                 ///< "real" | "sim"
  std::vector<std::size_t> scan_indices;  ///< which scans of input were used
  std::vector<ScanRealism> scans;   ///< one per used scan
  RealismHistograms pooled;
  double median_points = 0;         ///< points per scan (all points in the file)
  /// Kept share (ScanRealism::kept_share) over the scans where it is defined; NaN without classes.
  KeptSummary kept;
  double along_across_median = 0;   ///< I_xx / I_yy with all points, median over scans
  double semi_static_median = 0;    ///< semi-static share of points in range, median; NaN without classes
  /// The kept share split by frontage (ScanRealism::building_beside; needs ids):
  KeptSummary kept_building_beside;  ///< scans with a building beside the road
  KeptSummary kept_no_building;      ///< the others (car parks, parks, open land, junctions)
  /// The kept share per bin of the scans' semi-static share (config.semi_static_edges; one more
  /// bin than edges).
  std::vector<KeptSummary> kept_by_semi_static;
  /// ScanRealism::info_xx_by_id summed over the set's scans (ascending ids), and over those whose
  /// kept share is below config.low_kept_share (low_scans of them); empty without ids.
  std::vector<std::pair<std::uint32_t, double>> along_by_id, along_by_id_low;
  std::size_t low_scans = 0;
  /// Some scan came with per-point ids (labels or truth) and a defined kept share: the frontage and
  /// by-id parts exist.
  bool has_ids() const { return kept_building_beside.scans + kept_no_building.scans > 0; }
};

/// JS divergence in bits between a simulated and a real set's pooled histograms.
struct RealismPair {
  std::size_t sim = 0, real = 0;  ///< indices into RealismReport::sets
  double range = 0, linearity = 0, planarity = 0, scattering = 0;
};

/// The ground truth of one folder (realism_gt.h).
struct GroundTruthSet {
  std::string name, dir;
  std::string role;  ///< "real" | "sim"
  GroundTruthRealism stats;
};

struct RealismReport {
  RealismConfig config;
  std::vector<DataSetRealism> sets;  ///< the real sets, then the simulated ones, in the order given
  std::vector<RealismPair> pairs;    ///< every sim × real pair, sim-major
  std::vector<GroundTruthSet> ground_truths;  ///< real, then simulated; each folder once
  GroundTruthRealismConfig gt_config;
};

/// Kept share (median, p10, p90) of the scans in each semi-static bin (semi_static_bin over
/// `edges`); scans without classes fall in none.
std::vector<KeptSummary> kept_by_semi_static_bin(const std::vector<ScanRealism>& scans, const std::vector<double>& edges);

/// The ground truth of a folder: <dir>/gt/radar_odometry.csv, and for role "sim" the truth of
/// read_truth_radar_poses. Throws InputError naming the folder or file.
GroundTruthSet open_ground_truth(const std::string& dir, const std::string& role, const GroundTruthRealismConfig& config);

/// done of total scans; called on the calling thread about five times a second and once at the end.
using RealismProgressFn = std::function<void(std::size_t done, std::size_t total)>;

/// Opens every set (all errors before any work), computes the statistics of the chosen scans on
/// `threads` threads (results stored per scan, reduced in scan order), then the summaries and pairs.
RealismReport realism_report(const RealismOptions& options, const RealismProgressFn& progress = {});

/// Linear-interpolation percentile (numpy's default) of the finite values; NaN when there are none.
double percentile_of_finite(std::vector<double> values, double q);

std::string realism_to_text(const RealismReport& report);
std::string realism_to_json(const RealismReport& report);
/// realism_to_json written atomically (temporary file + rename).
void write_realism_json(const std::string& path, const RealismReport& report);

}  // namespace steadymap
