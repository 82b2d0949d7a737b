#pragma once
// Writing a simulated data set:
//   DIR/preset.json          the traversals in order: name, day, mapping, scans, time span
//   DIR/world_frame.json     the world frame W (paper eq. 3) all traversals refer to
//   DIR/<traversal>/         one per traversal, in the exact RobotCar layout:
//     velodyne_left/<stamp>.bin (+ .png), velodyne_left.timestamps, velodyne_left_labels/<stamp>.label,
//     gps/ins.csv, gps/gps.csv, gt/radar_odometry.csv, radar.timestamps, extrinsics/*.txt,
//     truth/ (README, world_frame.json, traversal.json, poses_velodyne.tum, velodyne_left/<stamp>.truth)
// Each traversal folder is written as "<name>.partial" and renamed when complete, so a killed run
// never leaves a folder that looks finished. Scans are cast in parallel (config.threads); every
// scan has its own random stream, so the bytes do not depend on the thread count.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "steadymap/simulator/config.h"
#include "steadymap/simulator/nav.h"
#include "steadymap/simulator/town.h"
#include "steadymap/simulator/traversal.h"

namespace steadymap::sim {

struct TraversalSummary {
  std::string name;
  int day = 0;
  bool mapping = false;
  std::size_t scans = 0;
  std::size_t points = 0;   ///< total over the scans
  double seconds = 0.0;     ///< wall time to write it
  double length_m = 0.0;    ///< distance driven
  std::uintmax_t bytes = 0; ///< on disk
};

struct SimulationSummary {
  std::vector<TraversalSummary> traversals;
  double seconds = 0.0;
  std::uintmax_t bytes = 0;
};

/// Where a simulation is. simulate() counts the scans over ALL traversals of the data set (so a rate
/// gives the ETA of the whole job) and names the current traversal in `detail` ("3/5 <name>");
/// write_traversal() alone counts the scans of its traversal. No formatting here: the caller shows it
/// (the CLI through its one progress display).
struct SimulationProgress {
  std::size_t scans_done = 0, scans_total = 0;
  std::string detail;
};

/// Called often (about every 50 ms while scans are cast, and once when a traversal is complete); the
/// last call of a successful simulate() has scans_done == scans_total. Throttling is the caller's.
using ProgressFn = std::function<void(const SimulationProgress& progress)>;

/// T_utm_world of the data set: the first INS pose (as written) of the first traversal.
struct WorldFrame {
  InsPose origin;
  std::string reference_traversal;
  Eigen::Isometry3d T_utm_world() const { return origin.T_utm_ins(); }
  std::string to_json() const;
};

/// Writes the whole data set under out_dir (created). Throws InputError on a bad config or an
/// unwritable folder.
SimulationSummary simulate(const SimulationConfig& config, const std::string& out_dir, const ProgressFn& progress = {});

/// Writes one traversal folder `dir` (and returns its world frame if `world` is null: the first
/// traversal defines it).
TraversalSummary write_traversal(const Traversal& traversal, const SimulationConfig& config, const std::string& dir,
                                 WorldFrame* world, bool define_world, const ProgressFn& progress);

}  // namespace steadymap::sim
