// The traffic of one traversal: traffic lights at some junctions (the same junctions every day,
// new phases every traversal), the ego and the other vehicles of its lane, and oncoming traffic.
#include <cmath>
#include <stdexcept>

#include "steadymap/simulator/traversal.h"

namespace steadymap::sim {
namespace {

std::vector<TrafficLight> lights_on(const LoopPath& lane, const Town& town, const SimulationConfig& c,
                                    const std::vector<double>& phases) {
  std::vector<TrafficLight> out;
  for (std::size_t j = 0; j < town.route_junctions.size(); ++j) {
    if (!(hash_uniform(c.seed, 77, j) < c.traffic.light_share)) continue;
    TrafficLight l;
    l.s_stop = lane.project(town.route_junctions[j]) - 9.0;
    if (l.s_stop < 0) l.s_stop += lane.length();
    l.period = c.traffic.light_period;
    l.red = c.traffic.red_fraction;
    l.phase = phases[j];
    out.push_back(l);
  }
  return out;
}

std::vector<LaneVehicle> lane_traffic(double length, double spacing, double avoid_s, const SimulationConfig& c, Rng& rng,
                                      std::vector<VehicleShape>* shapes) {
  const TrafficConfig& t = c.traffic;
  const int n = static_cast<int>(length / spacing);
  std::vector<LaneVehicle> out;
  for (int k = 0; k < n; ++k) {
    LaneVehicle v;
    v.s0 = avoid_s + 30.0 + k * (length - 60.0) / n + rng.uniform(0.0, 8.0);
    v.v_desired = rng.uniform(t.speed_min, t.speed_max);
    const VehicleShape shape = draw_vehicle(rng, t.mix);
    v.length = shape.length;
    if (rng.bernoulli(t.stop_and_go_share)) {
      for (int lap = 0; lap < 3; ++lap) {
        const double at = v.s0 + rng.uniform(40.0, length - 20.0) + lap * length;
        v.stops.emplace_back(at, rng.uniform(t.stop_min, t.stop_max));
      }
    }
    out.push_back(v);
    shapes->push_back(shape);
  }
  return out;
}

}  // namespace

void Traversal::simulate_traffic(Rng& rng) {
  const SimulationConfig& c = config_;
  const double L = town_.route.length();
  std::vector<double> phases;
  for (std::size_t j = 0; j < town_.route_junctions.size(); ++j) phases.push_back(rng.uniform(0.0, c.traffic.light_period));
  const double s_start = c.ego.start_s + rng.uniform(-c.ego.start_jitter, c.ego.start_jitter);
  LaneVehicle ego;
  ego.s0 = s_start;
  ego.v_desired = rng.uniform(c.traffic.ego_speed_min, c.traffic.ego_speed_max);
  ego.length = 4.5;
  ego.ego = true;
  std::vector<VehicleShape> shapes;
  std::vector<LaneVehicle> same = lane_traffic(L, c.traffic.same_direction_spacing, s_start, c, rng, &shapes);
  const std::size_t n_same = same.size();
  same.push_back(ego);
  const LaneRun run = simulate_lane(town_.route, lights_on(town_.route, town_, c, phases), same, c.traffic,
                                    -c.traffic.warmup, 7200.0, c.ego.standing_start, s_start + L + c.ego.overlap);
  if (!run.ego_finished) throw std::runtime_error("simulator: the ego did not finish its lap within two hours");
  ego_ = run.tracks.back();
  duration_ = run.t_finish - 0.3;
  if (c.ego.max_duration > 0) duration_ = std::min(duration_, c.ego.max_duration);
  std::vector<LaneVehicle> oncoming = lane_traffic(town_.oncoming.length(), c.traffic.oncoming_spacing,
                                                   town_.oncoming.length() - s_start, c, rng, &shapes);
  const LaneRun run2 = simulate_lane(town_.oncoming, lights_on(town_.oncoming, town_, c, phases), oncoming, c.traffic,
                                     -c.traffic.warmup, run.t_finish + 1.0, -1e9, 1e18);
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    TrafficVehicle tv;
    tv.lane = k < n_same ? 0 : 1;
    tv.shape = shapes[k];
    tv.track = k < n_same ? run.tracks[k] : run2.tracks[k - n_same];
    tv.object = kTrafficObjectBase + static_cast<std::uint32_t>(k);
    traffic_.push_back(tv);
  }
}

}  // namespace steadymap::sim
