#include "steadymap/simulator/traversal.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "steadymap/simulator/robotcar.h"
#include "steadymap/simulator/semantic.h"

namespace steadymap::sim {
namespace {

// Howard Hinnant's civil_from_days.
void civil_from_days(long z, int* y, int* m, int* d) {
  z += 719468;
  const long era = (z >= 0 ? z : z - 146096) / 146097;
  const long doe = z - era * 146097;
  const long yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const long doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const long mp = (5 * doy + 2) / 153;
  *d = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  *m = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  *y = static_cast<int>(yoe + era * 400 + (*m <= 2 ? 1 : 0));
}

}  // namespace

std::vector<TraversalSpec> traversal_specs(const SimulationConfig& config) {
  std::vector<TraversalSpec> out;
  for (std::size_t i = 0; i < config.schedule.size(); ++i) {
    TraversalSpec s;
    s.index = static_cast<int>(i);
    s.day = config.schedule[i].day;
    s.mapping = config.schedule[i].mapping;
    for (std::size_t k = 0; k < i; ++k) s.index_in_day += config.schedule[k].day == s.day;
    const long days = config.first_date_days + s.day;
    const double jitter = hash_uniform(config.seed, 101, static_cast<std::uint64_t>(i));
    const long seconds = std::lround((config.first_start_hour + 2.1 * s.index_in_day) * 3600.0 + jitter * 1800.0);
    s.start_us = (days * 86400L + seconds) * 1000000L + static_cast<long>(jitter * 1e6) % 1000000L;
    int y, m, d;
    civil_from_days(days, &y, &m, &d);
    char name[128];
    std::snprintf(name, sizeof name, "%04d-%02d-%02d-%02ld-%02ld-%02ld-radar-oxford-10k", y, m, d, seconds / 3600,
                  (seconds / 60) % 60, seconds % 60);
    s.name = name;
    out.push_back(s);
  }
  return out;
}

Traversal::Traversal(const Town& town, const SimulationConfig& config, const TraversalSpec& spec)
    : town_(town), config_(config), spec_(spec), T_stereo_velo_(T_stereo("velodyne_left")) {
  Rng rng(stream_seed(config.seed, kTraversalStream, static_cast<std::uint64_t>(spec.index)));
  parked_ = draw_parked_vehicles(town, config.parking, spec.day, spec.index_in_day, config.seed);
  std::vector<Primitive> world = town.primitives;
  const std::vector<Primitive> cars = parked_primitives(town, parked_);
  world.insert(world.end(), cars.begin(), cars.end());
  grid_ = SceneGrid(std::move(world), 2.0);
  lateral_offset_ = rng.normal(0.0, config.ego.lateral_sigma);
  wander_length_ = rng.uniform(40.0, 120.0);
  wander_phase_ = rng.uniform(0.0, 2.0 * M_PI);
  simulate_traffic(rng);
  pedestrians_ = draw_pedestrians(town, config.traffic, stream_seed(config.seed, kTrafficStream, spec.index, 7));
  const double t0 = spec.start_us + 0.05e6 + rng.uniform(0.0, 0.05e6);
  scans_ = scan_timings(config.lidar, t0, spec.start_us + duration_ * 1e6, rng);
}

std::uint64_t Traversal::scan_stream(std::size_t k) const {
  return stream_seed(config_.seed, kScanStream, static_cast<std::uint64_t>(spec_.index), k);
}

Eigen::Isometry3d Traversal::T_local_stereo_at(Timestamp stamp_us) const {
  return T_local_stereo(static_cast<double>(stamp_us - spec_.start_us) * 1e-6);
}

Eigen::Isometry3d Traversal::T_local_stereo(double t) const {
  const EgoConfig& e = config_.ego;
  const double s = ego_.s_at(t);
  const double v = ego_.v_at(t);
  const double accel = (ego_.v_at(t + 0.25) - ego_.v_at(t - 0.25)) / 0.5;  // smoothed, for the body pitch
  const PathSample ps = town_.route.at(s);
  const double k = 2.0 * M_PI / wander_length_;
  const double offset = lateral_offset_ + e.wander * std::sin(k * s + wander_phase_);
  const double heading = ps.heading - std::atan(e.wander * k * std::cos(k * s + wander_phase_));
  const Eigen::Vector2d p = ps.p - offset * left_of(ps.heading);  // offset > 0: towards the right
  const Eigen::Vector2d g = town_.ground.elevation_model().gradient(p.x(), p.y());
  const Eigen::Vector2d fwd(std::cos(heading), std::sin(heading)), right(-fwd.y(), fwd.x());
  const double pitch = std::atan(g.dot(fwd)) + e.pitch_per_accel * accel;
  const double roll = -std::atan(g.dot(right)) - e.roll_per_accel * v * v * ps.curvature;
  const double z = -(town_.ground.elevation(p.x(), p.y()) + kStereoHeight);
  return se3_from_xyzrpy(p.x(), p.y(), z, roll, pitch, heading);
}

void Traversal::moving_primitives(double t, const std::vector<int>& vehicles, const std::vector<int>& people,
                                  std::vector<Primitive>* out) const {
  out->clear();
  for (int i : vehicles) {
    const TrafficVehicle& tv = traffic_[static_cast<std::size_t>(i)];
    const PathSample ps = (tv.lane == 0 ? town_.route : town_.oncoming).at(tv.track.s_at(t));
    const bool moving = tv.track.v_at(t) > 0.3;
    const std::size_t first = out->size();
    vehicle_primitives(tv.shape, ps.p, ps.heading, town_.ground.base_z(ps.p.x(), ps.p.y()),
                       moving ? DynamicClass::kDynamic : DynamicClass::kSemiStatic, tv.object, out);
    if (moving) {
      for (std::size_t k = first; k < out->size(); ++k) (*out)[k].surface.semantic = kitti::moving_id(tv.shape.semantic());
    }
  }
  for (int i : people) {
    const Pedestrian& p = pedestrians_[static_cast<std::size_t>(i)];
    const Eigen::Vector2d c = p.position(t);
    Primitive prim = person_primitive(c, p.height, town_.ground.base_z(c.x(), c.y()),
                                      p.speed > 0 ? DynamicClass::kDynamic : DynamicClass::kSemiStatic, p.object);
    if (p.speed > 0) prim.surface.semantic = kitti::kMovingPerson;
    out->push_back(prim);
  }
}

}  // namespace steadymap::sim
