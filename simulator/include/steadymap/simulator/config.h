#pragma once
// Everything that decides a simulated data set. The same config and seed give byte-identical
// files; presets (presets.h) fill it for tiny / demo / paper.
#include <cstdint>
#include <string>
#include <vector>

#include "steadymap/simulator/day.h"
#include "steadymap/simulator/labels.h"
#include "steadymap/simulator/lidar.h"
#include "steadymap/simulator/town.h"
#include "steadymap/simulator/traffic.h"

namespace steadymap::sim {

/// How the recording vehicle is driven round the loop.
struct EgoConfig {
  double start_s = 25.0;          ///< m along the route where traversals start
  double start_jitter = 4.0;      ///< m, uniform ± per traversal
  double standing_start = 1.0;    ///< s standing still after the recording starts (< −warmup: already moving)
  double overlap = 25.0;          ///< m driven past one full lap
  double lateral_sigma = 0.2;     ///< m (1σ), per-traversal offset from the lane centre
  double wander = 0.15;           ///< m, amplitude of a slow lateral wander
  double pitch_per_accel = 0.008; ///< rad per m/s² (nose up when accelerating)
  double roll_per_accel = 0.01;   ///< rad per m/s² of lateral acceleration (leaning out of bends)
  double max_duration = 0.0;      ///< s, cut the recording after this (0 = the whole lap); for tests
};

/// INS (NovAtel-like, 50 Hz), consumer GPS (5 Hz) and radar ground-truth odometry (4 Hz).
struct NavConfig {
  double ins_period_us = 20000.0;      ///< µs (50 Hz)
  double ins_jitter_us = 60.0;         ///< µs (1σ) on each stamp
  double ins_white_xy = 0.015;         ///< m (1σ) white position noise, north and east
  double ins_white_z = 0.02;           ///< m (1σ) down
  double ins_drift_xy = 0.25;          ///< m, stationary σ of the slow position drift (Gauss–Markov)
  double ins_drift_z = 0.15;           ///< m
  double ins_drift_tau = 150.0;        ///< s, drift correlation time
  double ins_attitude_white = 0.0005;  ///< rad (1σ) on roll, pitch and yaw
  double ins_yaw_drift = 0.002;        ///< rad, stationary σ of a slow yaw error
  double ins_velocity_white = 0.02;    ///< m/s (1σ)
  int ins_bad_spans = 2;               ///< spans per traversal with a status other than INS_SOLUTION_GOOD
  double ins_bad_min = 0.4;            ///< s, length of such a span
  double ins_bad_max = 2.5;            ///< s
  double ins_bad_error = 1.0;          ///< m, extra position error during it
  double gps_period_us = 200000.0;     ///< µs (5 Hz)
  double gps_drift = 1.2;              ///< m, stationary σ of the GPS error (Gauss–Markov)
  double gps_tau = 40.0;               ///< s
  double gps_white = 0.35;             ///< m (1σ)
  double radar_period_us = 251900.0;   ///< µs between sweeps (4 Hz)
  double radar_jitter_us = 300.0;      ///< µs (1σ)
  double radar_mid_sweep_us = 126000.0;  ///< µs from sweep start to the pose time (source_timestamp)
  // The radar ground truth's error (CONVENTIONS §1.5.1): each true radar pose is perturbed by a slow
  // error (position in the local frame and heading; a smooth, second-order Gauss–Markov process)
  // and a jitter (in the radar frame; first order), both over the distance driven, and the rows
  // are the differences of the
  // perturbed poses: chained they give truth + error, which stays bounded. Neither part changes
  // while the vehicle stands (the real rows at rest are below 0.5 mm and 0.02 mrad).
  double gt_slow_xy = 0.78;          ///< m, stationary σ per axis of the slow position error (real loop closure 1.55 m / 2)
  double gt_slow_length = 1000.0;    ///< m driven, correlation length of the slow error (an assumption; heading σ = gt_slow_xy·√2 / this)
  double gt_jitter_x = 0.0062;       ///< m (1σ), jitter along the radar x axis
  double gt_jitter_y = 0.0017;       ///< m (1σ), across it
  double gt_jitter_yaw = 0.00043;    ///< rad (1σ)
  double gt_jitter_length = 0.5;     ///< m driven, correlation length of the jitter (white at driving speeds)
};

/// One traversal of the data set, in recording order.
struct ScheduleEntry {
  int day = 0;           ///< days since the first day
  bool mapping = false;  ///< a mapping traversal (first of the first and of the last day)
};

struct SimulationConfig {
  std::string preset = "tiny";
  std::uint64_t seed = 1;
  bool raw_png = true;           ///< also write velodyne_left/<stamp>.png (the raw 106-row layout)
  int threads = 0;               ///< worker threads for scans; 0 = all hardware threads
  std::vector<ScheduleEntry> schedule{{0, true}, {1, false}};
  int first_date_days = 17906;   ///< days since 1970-01-01 of day 0 (17906 = 2019-01-10)
  double first_start_hour = 10.6;  ///< h UTC of the first traversal of a day (later ones follow)
  TownConfig town;
  TrafficConfig traffic;
  ParkingConfig parking;
  EgoConfig ego;
  LidarConfig lidar;
  NavConfig nav;
  LabelNoiseConfig labels;
};

}  // namespace steadymap::sim
