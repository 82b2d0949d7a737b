#include "steadymap/simulator/traffic.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace steadymap::sim {
namespace {

// Speed limit along the lane from its curvature, with room to brake before each bend.
std::vector<double> speed_limits(const LoopPath& path, const TrafficConfig& c, double ds) {
  const std::size_t n = static_cast<std::size_t>(std::ceil(path.length() / ds));
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double k = std::abs(path.at(i * ds).curvature);
    v[i] = k > 1e-6 ? std::sqrt(c.lateral_accel / k) : 50.0;
  }
  for (int lap = 0; lap < 2; ++lap) {
    for (std::size_t k = n; k-- > 0;) v[k] = std::min(v[k], std::sqrt(v[(k + 1) % n] * v[(k + 1) % n] + 2.0 * c.b_comfort * 0.5 * ds));
  }
  return v;
}

double idm(const TrafficConfig& c, double v, double v0, double gap, double dv) {
  const double free = 1.0 - std::pow(v / std::max(v0, 0.1), 4);
  double inter = 0.0;
  if (gap < 1e8) {
    const double s_star = c.min_gap + std::max(0.0, v * c.headway + v * dv / (2.0 * std::sqrt(c.a_max * c.b_comfort)));
    inter = std::pow(s_star / std::max(gap, 0.1), 2);
  }
  return std::max(-9.0, c.a_max * (free - inter));
}

double wrap(double x, double L) {
  x = std::fmod(x, L);
  return x < 0 ? x + L : x;
}

}  // namespace

bool TrafficLight::red_at(double t) const { return wrap(t + phase, period) < red * period; }

double Track::s_at(double t) const {
  const double f = std::clamp((t - t0) / dt, 0.0, static_cast<double>(s.size() - 1));
  const std::size_t k = std::min(static_cast<std::size_t>(f), s.size() - 2);
  const double tau = (f - static_cast<double>(k)) * dt;
  const double a = (v[k + 1] - v[k]) / dt;
  return s[k] + v[k] * tau + 0.5 * a * tau * tau;
}

double Track::v_at(double t) const {
  const double f = std::clamp((t - t0) / dt, 0.0, static_cast<double>(s.size() - 1));
  const std::size_t k = std::min(static_cast<std::size_t>(f), s.size() - 2);
  const double w = f - static_cast<double>(k);
  return (1 - w) * v[k] + w * v[k + 1];
}

namespace {

// The state of one lane while it is simulated.
struct Lane {
  const std::vector<TrafficLight>& lights;
  const std::vector<LaneVehicle>& vehicles;
  const TrafficConfig& c;
  double L;
  std::vector<double> limit;  // speed limit every metre
  std::vector<double> s, v, wait, acc;
  std::vector<std::size_t> next_stop, order;

  // Gap (m) to what vehicle k must not run into and the speed difference to it: the vehicle ahead,
  // a red light it can still stop for, or the place of its next planned stop.
  std::pair<double, double> obstacle(std::size_t k, std::size_t lead, double t) {
    const LaneVehicle& me = vehicles[k];
    double gap = 1e9, dv = 0.0;
    if (lead != k) {
      gap = wrap(s[lead] - s[k], L) - 0.5 * (vehicles[lead].length + me.length);
      dv = v[k] - v[lead];
    }
    const double front = s[k] + 0.5 * me.length;
    for (const TrafficLight& light : lights) {
      const double d = wrap(light.s_stop - front, L);
      if (d < 70.0 && light.red_at(t) && d > v[k] * v[k] / 8.0 && d < gap) {
        gap = d;
        dv = v[k];
      }
    }
    if (next_stop[k] < me.stops.size()) {
      const auto& [s_stop, duration] = me.stops[next_stop[k]];
      const double d = s_stop - front;
      if (d < 3.0 && v[k] < 0.05) wait[k] += c.dt;
      if (wait[k] >= duration || d < -5.0) {  // done waiting (or passed it): on to the next one
        ++next_stop[k];
        wait[k] = 0.0;
      } else if (d < 70.0 && d + c.min_gap < gap) {
        gap = std::max(0.0, d + c.min_gap);
        dv = v[k];
      }
    }
    return {gap, dv};
  }

  // One IDM step of all vehicles at once.
  void step(double t, int ego, double ego_release) {
    const std::size_t n = s.size();
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return wrap(s[a], L) < wrap(s[b], L); });
    for (std::size_t r = 0; r < n; ++r) {
      const std::size_t k = order[r];
      const auto [gap, dv] = obstacle(k, order[(r + 1) % n], t);
      const double v0 = std::min(vehicles[k].v_desired, limit[static_cast<std::size_t>(wrap(s[k], L)) % limit.size()]);
      acc[k] = (static_cast<int>(k) == ego && t < ego_release) ? 0.0 : idm(c, v[k], v0, gap, dv);
    }
    for (std::size_t k = 0; k < n; ++k) {
      const double v_new = std::max(0.0, v[k] + acc[k] * c.dt);
      s[k] += 0.5 * (v[k] + v_new) * c.dt;
      v[k] = v_new;
    }
  }
};

}  // namespace

LaneRun simulate_lane(const LoopPath& path, const std::vector<TrafficLight>& lights,
                      const std::vector<LaneVehicle>& vehicles, const TrafficConfig& c, double t_begin, double t_end,
                      double ego_release, double ego_finish_s) {
  const std::size_t n = vehicles.size();
  Lane lane{lights, vehicles, c, path.length(), speed_limits(path, c, 1.0), {}, std::vector<double>(n, 0.0),
            std::vector<double>(n, 0.0), std::vector<double>(n, 0.0), std::vector<std::size_t>(n, 0),
            std::vector<std::size_t>(n)};
  LaneRun run;
  run.tracks.resize(n);
  int ego = -1;
  for (std::size_t k = 0; k < n; ++k) {
    lane.s.push_back(vehicles[k].s0);
    if (vehicles[k].ego) ego = static_cast<int>(k);
    run.tracks[k].t0 = t_begin;
    run.tracks[k].dt = c.dt;
  }
  auto record = [&] {
    for (std::size_t k = 0; k < n; ++k) {
      run.tracks[k].s.push_back(lane.s[k]);
      run.tracks[k].v.push_back(lane.v[k]);
    }
  };
  record();
  double t = t_begin;
  for (; t < t_end; t += c.dt) {
    lane.step(t, ego, ego_release);
    record();
    if (ego >= 0 && lane.s[static_cast<std::size_t>(ego)] >= ego_finish_s) {
      run.ego_finished = true;
      t += c.dt;
      break;
    }
  }
  run.t_finish = t;
  return run;
}

}  // namespace steadymap::sim
