#pragma once
// One traversal: a drive round the loop on one day, with that day's parked vehicles, traffic and
// people. It knows the true pose of the vehicle at every instant and casts the Velodyne's rays for
// any of its scans on demand (thread-safe: scans only read the traversal).
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "steadymap/simulator/config.h"
#include "steadymap/simulator/scene_grid.h"

namespace steadymap::sim {

struct TraversalSpec {
  std::string name;          ///< <YYYY-MM-DD-HH-MM-SS>-radar-oxford-10k
  int index = 0;             ///< position in the schedule
  int day = 0;               ///< days since the first day
  int index_in_day = 0;      ///< 0 for the first traversal of its day
  bool mapping = false;
  Timestamp start_us = 0;    ///< UNIX µs of t = 0 (the name's time)
};

/// The specs of a schedule: names, start times (UTC) and indices.
std::vector<TraversalSpec> traversal_specs(const SimulationConfig& config);

/// A vehicle of the traffic, on one of the two lanes.
struct TrafficVehicle {
  int lane = 0;  ///< 0 = the ego's direction (route), 1 = oncoming
  VehicleShape shape;
  Track track;
  std::uint32_t object = 0;
};

class Traversal {
 public:
  /// Simulates the traffic of the traversal; throws std::runtime_error if the ego cannot finish.
  Traversal(const Town& town, const SimulationConfig& config, const TraversalSpec& spec);

  const TraversalSpec& spec() const { return spec_; }
  const Town& town() const { return town_; }
  /// s, length of the recording (t ∈ [0, duration]).
  double duration() const { return duration_; }
  /// True pose of the vehicle (stereo) frame in frame L at t seconds after start_us.
  Eigen::Isometry3d T_local_stereo(double t) const;
  /// Same, at a UNIX stamp.
  Eigen::Isometry3d T_local_stereo_at(Timestamp stamp_us) const;
  /// m driven between t = 0 and t = duration.
  double distance_driven() const { return ego_.s_at(duration_) - ego_.s_at(0.0); }
  /// Speed (m/s) of the ego at t.
  double ego_speed(double t) const { return ego_.v_at(t); }
  const std::vector<ScanTiming>& scans() const { return scans_; }
  /// Casts scan k. `scratch` belongs to the calling thread.
  SimScan generate_scan(std::size_t k, CastScratch& scratch) const;
  const std::vector<ParkedVehicle>& parked() const { return parked_; }
  const std::vector<TrafficVehicle>& traffic() const { return traffic_; }
  const std::vector<Pedestrian>& pedestrians() const { return pedestrians_; }
  const SceneGrid& grid() const { return grid_; }
  /// Seed of the per-scan stream of scan k (noise, dropouts, labels).
  std::uint64_t scan_stream(std::size_t k) const;

 private:
  void simulate_traffic(Rng& rng);
  void moving_primitives(double t, const std::vector<int>& vehicles, const std::vector<int>& people,
                         std::vector<Primitive>* out) const;
  /// Traffic (indices into traffic_) and people that can be within range at t.
  void near_actors(double t, std::vector<int>* vehicles, std::vector<int>* people) const;
  /// Nearest hit of a ray (frame L) with the ground, the world and the given moving primitives.
  bool cast_ray(const Ray& ray, std::uint64_t key, const std::vector<const Primitive*>& moving, CastScratch& scratch,
                RayHit* best) const;
  const Town& town_;
  const SimulationConfig& config_;
  TraversalSpec spec_;
  std::vector<ParkedVehicle> parked_;
  SceneGrid grid_;
  Track ego_;
  double lateral_offset_ = 0.0, wander_length_ = 80.0, wander_phase_ = 0.0;
  std::vector<TrafficVehicle> traffic_;
  std::vector<Pedestrian> pedestrians_;
  std::vector<ScanTiming> scans_;
  double duration_ = 0.0;
  Eigen::Isometry3d T_stereo_velo_ = Eigen::Isometry3d::Identity();
};

}  // namespace steadymap::sim
