#pragma once
// Traffic on the two lanes of the route loop: the intelligent driver model (IDM, Treiber et al.
// 2000) for every vehicle, the ego included, with traffic lights at junctions and vehicles that
// stop for a while and start again. Motion is 1D along a LoopPath; the result is one Track per
// vehicle (arc length and speed every dt).
#include <utility>
#include <vector>

#include "steadymap/simulator/path.h"
#include "steadymap/simulator/vehicles.h"

namespace steadymap::sim {

struct TrafficConfig {
  double a_max = 1.6;                   ///< m/s², IDM maximum acceleration
  double b_comfort = 2.0;               ///< m/s², IDM comfortable deceleration
  double headway = 1.4;                 ///< s, IDM time headway
  double min_gap = 2.5;                 ///< m, IDM standstill gap
  double lateral_accel = 2.6;           ///< m/s², sets the speed through bends
  double dt = 0.05;                     ///< s, integration step
  double warmup = 30.0;                 ///< s simulated before the recording starts
  double same_direction_spacing = 110;  ///< m of lane per vehicle driving the ego's way
  double oncoming_spacing = 80;         ///< m of lane per oncoming vehicle
  double speed_min = 9.0;               ///< m/s, desired speeds of traffic, uniform in [min, max]
  double speed_max = 13.0;              ///< m/s
  double ego_speed_min = 9.5;           ///< m/s, the ego's desired cruise speed, drawn per traversal
  double ego_speed_max = 12.0;          ///< m/s
  double light_share = 0.4;             ///< share of route junctions with traffic lights
  double light_period = 30.0;           ///< s, one red + green cycle
  double red_fraction = 0.4;            ///< share of the cycle that is red
  double stop_and_go_share = 0.35;      ///< share of traffic vehicles that stop once per lap for a while
  double stop_min = 3.0;                ///< s, duration of such a stop
  double stop_max = 12.0;               ///< s
  VehicleMix mix{0.12, 0.03, 0.06};     ///< vehicle types of traffic (van, truck, bus)
  double pedestrians_per_100m = 4.0;    ///< people on the sidewalks per 100 m of walkway
  double standing_share = 0.25;         ///< share of people standing still (semi-static)
};

struct TrafficLight {
  double s_stop = 0.0;    ///< m, stop line on the lane
  double period = 40.0;   ///< s
  double red = 0.45;      ///< share of the period that is red
  double phase = 0.0;     ///< s
  bool red_at(double t) const;
};

/// Motion along a lane: unwrapped arc length s and speed v sampled every dt from t0 (constant
/// acceleration in between).
struct Track {
  double t0 = 0.0, dt = 0.05;
  std::vector<double> s, v;
  double s_at(double t) const;
  double v_at(double t) const;
  double t_end() const { return t0 + dt * static_cast<double>(s.size() - 1); }
};

struct LaneVehicle {
  double s0 = 0.0;          ///< m, arc length at the start
  double v_desired = 10.0;  ///< m/s
  double length = 4.5;      ///< m
  bool ego = false;         ///< held still until the release time; the run ends when it finishes
  std::vector<std::pair<double, double>> stops;  ///< (arc length m, seconds) to stop and wait, in order
};

struct LaneRun {
  std::vector<Track> tracks;  ///< one per vehicle, same order
  double t_finish = 0.0;      ///< s, when the ego reached its finish (or t_end)
  bool ego_finished = false;
};

/// Runs IDM on one lane from t_begin until the ego passes ego_finish_s or t_end. The ego (at most
/// one) stands still until ego_release.
LaneRun simulate_lane(const LoopPath& path, const std::vector<TrafficLight>& lights,
                      const std::vector<LaneVehicle>& vehicles, const TrafficConfig& config, double t_begin,
                      double t_end, double ego_release, double ego_finish_s);

}  // namespace steadymap::sim
