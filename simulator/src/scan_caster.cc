// Casting one Velodyne scan: every column from the vehicle pose at its own time stamp (no motion
// compensation), every laser against the ground, the static world with the day's parked vehicles
// (grid) and the traffic and people near the vehicle (their pose at the column's time).
#include <algorithm>
#include <cmath>
#include <vector>

#include "steadymap/simulator/robotcar.h"
#include "steadymap/simulator/traversal.h"

namespace steadymap::sim {
namespace {

// Which (laser, raw azimuth) firings hit the vehicle itself: fixed, computed once.
const std::vector<std::uint32_t>& own_vehicle_mask() {
  static const std::vector<std::uint32_t> mask = [] {
    std::vector<std::uint32_t> m(kHdl32AzimuthUnits, 0);
    for (int a = 0; a < kHdl32AzimuthUnits; ++a) {
      const double az = a * 2.0 * M_PI / kHdl32AzimuthUnits;
      for (int k = 0; k < kHdl32Lasers; ++k) {
        if (hits_own_vehicle(hdl32_direction(k, az))) m[a] |= 1u << k;
      }
    }
    return m;
  }();
  return mask;
}

// A moving primitive with the bearing interval (frame L, from the sensor) it can be hit in.
struct Bearing {
  double ux = 1.0, uy = 0.0;  ///< unit vector from the sensor to the centre
  double cos_half = -1.0;     ///< cos of the half width of the interval
};

void bearings(const std::vector<Primitive>& prims, const Eigen::Vector3d& origin, std::vector<Bearing>* out) {
  out->resize(prims.size());
  for (std::size_t i = 0; i < prims.size(); ++i) {
    const Primitive& p = prims[i];
    const double dx = p.cx - origin.x(), dy = p.cy - origin.y();
    const double dist = std::sqrt(dx * dx + dy * dy), r = p.footprint_radius() + 0.5;  // 0.5 m: more than any motion between re-posings
    // Rays of a column fan out sideways by up to ~0.1 rad (tilted sensor, steep lasers).
    const double half = dist <= r ? 4.0 : std::asin(r / dist) + 0.1;
    (*out)[i] = {dist > 0 ? dx / dist : 1.0, dist > 0 ? dy / dist : 0.0, half >= M_PI ? -2.0 : std::cos(half)};
  }
}

std::uint8_t intensity_of(const RayHit& hit, const Eigen::Vector3d& dir, double range, double noise) {
  const double incidence = std::abs(hit.normal.dot(dir));
  // Scaled so that the mean (~16) and the spread match the real sample's intensities.
  const double value =
      0.65 * hit.surface.reflectivity * (0.3 + 0.7 * incidence) / std::sqrt(1.0 + (range / 40.0) * (range / 40.0)) + noise;
  return static_cast<std::uint8_t>(std::clamp(std::lround(value), 1L, 255L));
}

// The moving primitives a column's rays can meet: those whose bearing interval holds the column's.
void column_candidates(const std::vector<Primitive>& moving, const std::vector<Bearing>& bearing,
                       const Eigen::Vector3d& level, std::vector<const Primitive*>* out) {
  const double n = std::sqrt(level.x() * level.x() + level.y() * level.y());
  const double bx = level.x() / n, by = level.y() / n;
  out->clear();
  for (std::size_t i = 0; i < moving.size(); ++i) {
    if (bx * bearing[i].ux + by * bearing[i].uy > bearing[i].cos_half) out->push_back(&moving[i]);
  }
}

// The sensor's measurement of a hit: range noise, dropouts, 2 mm quantisation, range limits.
// False when it gives no return.
bool measure(const RayHit& hit, const Ray& ray, const LidarConfig& lc, double edge_width, Rng& rng, SimReturn* r) {
  const double range = hit.t + rng.normal(0.0, lc.range_noise);
  const double dark = 1.0 - std::min(1.0, hit.surface.reflectivity / 120.0);
  const double far = range / lc.max_range;
  if (rng.uniform() < lc.dropout + lc.far_dropout * dark * far * far) return false;
  const long raw = std::lround(range / kHdl32RangeResolution);
  if (raw * kHdl32RangeResolution <= lc.min_range || raw * kHdl32RangeResolution > lc.max_range || raw > 65535) return false;
  r->range_raw = static_cast<std::uint16_t>(raw);
  r->intensity = intensity_of(hit, ray.direction, range, rng.normal(0.0, lc.intensity_noise));
  r->dynamic = static_cast<std::uint8_t>(hit.surface.dynamic);
  r->semantic = hit.surface.semantic;
  r->vehicle_edge = (hit.surface.flags & kVehicle) && hit.edge_distance < edge_width;
  r->object = hit.surface.object;
  return true;
}

}  // namespace

void Traversal::near_actors(double t, std::vector<int>* vehicles, std::vector<int>* people) const {
  const double range = config_.lidar.max_range;
  const Eigen::Vector2d ego = T_local_stereo(t).translation().head<2>();
  for (std::size_t i = 0; i < traffic_.size(); ++i) {
    const TrafficVehicle& tv = traffic_[i];
    const Eigen::Vector2d p = (tv.lane == 0 ? town_.route : town_.oncoming).at(tv.track.s_at(t)).p;
    if ((p - ego).norm() < range + 20.0) vehicles->push_back(static_cast<int>(i));
  }
  for (std::size_t i = 0; i < pedestrians_.size(); ++i) {
    if ((pedestrians_[i].position(t) - ego).norm() < range + 5.0) people->push_back(static_cast<int>(i));
  }
}

bool Traversal::cast_ray(const Ray& ray, std::uint64_t key, const std::vector<const Primitive*>& moving,
                         CastScratch& scratch, RayHit* best) const {
  RayHit hit;
  best->t = config_.lidar.max_range + 0.1;
  bool found = town_.ground.cast(ray, best->t, best);
  if (grid_.cast(ray, best->t, key, scratch, &hit)) {
    *best = hit;
    found = true;
  }
  for (const Primitive* p : moving) {
    if (intersect(*p, ray, best->t, key, &hit) && hit.t < best->t) {
      *best = hit;
      found = true;
    }
  }
  return found;
}

SimScan Traversal::generate_scan(std::size_t k, CastScratch& scratch) const {
  const LidarConfig& lc = config_.lidar;
  const ScanTiming& tm = scans_.at(k);
  SimScan scan;
  scan.timing = tm;
  const std::size_t cols = static_cast<std::size_t>(tm.columns);
  scan.azimuth_raw.resize(cols);
  scan.column_stamps.resize(cols);
  scan.returns.assign(cols * kHdl32Lasers, SimReturn{});
  Rng rng(scan_stream(k));
  const std::uint64_t key0 = scan_stream(k) ^ 0x5bd1e995ull;
  const std::vector<std::uint32_t>& mask = own_vehicle_mask();
  std::vector<int> near_vehicles, near_people;  // traffic and people that can be in range
  near_actors(static_cast<double>(tm.stamp_us - spec_.start_us) * 1e-6, &near_vehicles, &near_people);
  // Traffic and people are re-posed every ~0.55 ms (12 firings: under 1 cm of their motion).
  const int refresh = std::max(1, 12 / lc.firing_decimation);
  std::vector<Primitive> moving;
  std::vector<Bearing> moving_bearing;
  std::vector<const Primitive*> column_moving;
  for (std::size_t c = 0; c < cols; ++c) {
    const Timestamp stamp = scan.column_stamps[c] = tm.column_stamp(static_cast<int>(c));
    const std::uint16_t az_raw = scan.azimuth_raw[c] = tm.column_azimuth_raw(static_cast<int>(c));
    const double t = static_cast<double>(stamp - spec_.start_us) * 1e-6;
    const Eigen::Isometry3d T_local_velo = T_local_stereo(t) * T_stereo_velo_;  // this column's pose
    Ray ray;
    ray.origin = T_local_velo * Eigen::Vector3d(0.0, 0.0, -kHdl32BaseToFire);
    if (c % static_cast<std::size_t>(refresh) == 0) {
      moving_primitives(t, near_vehicles, near_people, &moving);
      bearings(moving, ray.origin, &moving_bearing);
    }
    const double az = az_raw * (2.0 * M_PI / kHdl32AzimuthUnits), sin_az = std::sin(az), cos_az = std::cos(az);
    column_candidates(moving, moving_bearing, T_local_velo.linear() * Eigen::Vector3d(sin_az, -cos_az, 0.0), &column_moving);
    for (int laser = 0; laser < kHdl32Lasers; ++laser) {
      if (mask[az_raw] & (1u << laser)) continue;  // the vehicle itself
      ray.direction = T_local_velo.linear() * hdl32_direction(laser, sin_az, cos_az);
      RayHit hit;
      if (!cast_ray(ray, key0 + c * 64 + static_cast<std::uint64_t>(laser), column_moving, scratch, &hit)) continue;
      measure(hit, ray, lc, config_.labels.edge_width, rng, &scan.returns[static_cast<std::size_t>(laser) * cols + c]);
    }
  }
  return scan;
}

}  // namespace steadymap::sim
