#pragma once
// What both modes of bench_localization share: the options, the per-method timings and errors,
// the table / JSON output, and the map's cell means as a point cloud (the PCL NDT target).
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bench_localization_pcl.h"

namespace steadymap::bench {

struct Options {
  // Both modes.
  std::vector<std::size_t> particles{250, 500, 1000};
  std::size_t threads = 2;      ///< NDT-MCL scoring threads (PCL NDT runs on one).
  std::size_t scans = 0;        ///< 0: the whole drive / traversal.
  double rate_hz = 20.0;        ///< Scan rate for the real-time factor (Velodyne HDL-32E: 20 Hz).
  std::string json;             ///< Optional JSON file of the rows.
  bool pcl = true;              ///< --pcl 0 skips the PCL comparison.
  std::size_t max_cells = 150;  ///< NdtMclConfig::measurement.max_scan_cells (its default).
  std::vector<std::size_t> refine{1};  ///< NdtMclConfig::refinement.enabled per run (--refine 0,1: both).
  std::vector<double> pcl_resolutions{2.0};  ///< PCL NDT voxel [m]; Autoware's default is 2.0.
  double pcl_leaf = 1.0;        ///< Voxel-grid leaf of each scan before PCL aligns it [m].
  // Toy world only.
  int azimuths = 1800;          ///< Beams per ring: 1800 gives ~20k points per scan, like RobotCar's .bin.
  // Real traversal (--map given).
  std::string map;              ///< Archive (.h5); its georeference is the world frame.
  std::string traversal;        ///< Traversal folder (velodyne_left, gps/ins.csv).
  std::string reference;        ///< TUM of T_world_velo: the start pose and the ATE.
  std::string extrinsics;       ///< Empty: <traversal>/extrinsics, else the SDK values.
  std::string odometry = "auto";  ///< ins | reference | auto (ins when gps/ins.csv exists).
  double odo_scale_error = 0.02;  ///< --odometry reference: translation of each increment × (1 + this).
  double odo_yaw_bias = 0.01;     ///< --odometry reference: yaw added per second of travel [rad/s].
  bool deskew = true;             ///< Motion-compensate each sweep (MapperConfig::deskew default).
  double scan_period_s = 0.05;    ///< Sweep duration for deskewing [s] (MapperConfig::scan_period).
};

/// Parses argv (pairs "--key value"); prints the usage and exits(2) on an unknown key.
Options parse_options(int argc, char** argv);

/// CPU time of the whole process (all threads) [ms].
double process_cpu_ms();

struct Timing {
  std::vector<double> wall_ms, cpu_ms;  ///< Per scan.
  static double mean(const std::vector<double>& v);
  static double percentile(std::vector<double> v, double p);
};

struct Row {
  std::string method;
  bool is_pcl = false;
  std::size_t particles = 0;  ///< NDT-MCL rows.
  Timing timing;
  double ate = std::numeric_limits<double>::quiet_NaN();     ///< RMSE of ‖t_est − t_ref‖ (3-D) [m].
  double ate_xy = std::numeric_limits<double>::quiet_NaN();  ///< RMSE of the horizontal error [m].
  std::size_t scans = 0, lost = 0, associated = 0;
};

/// Prints the table and the PCL / NDT-MCL(500) time ratios; writes the JSON when o.json is set.
void report(const std::vector<Row>& rows, const Options& o);

/// "(res 2.0 m, scan leaf 1.0 m, 1 thread)": the PCL settings for a table row.
std::string pcl_label(const PclNdtSettings& settings);

/// Mean of every occupied map cell with a Gaussian (world frame): what the archive holds.
std::vector<Eigen::Vector3f> map_cell_means(const std::string& archive);

}  // namespace steadymap::bench
