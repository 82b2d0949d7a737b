// The traffic model: free acceleration, following without collisions, stopping at red lights.
#include <gtest/gtest.h>

#include "steadymap/simulator/traffic.h"

namespace steadymap::sim {
namespace {

LoopPath square() { return LoopPath::through({{0, 0}, {200, 0}, {200, 200}, {0, 200}}, 1.75, 10.0, 14.0); }

TEST(Traffic, FreeVehicleReachesItsDesiredSpeedOnAStraight) {
  TrafficConfig c;
  LaneVehicle v;
  v.s0 = 0.0;
  v.v_desired = 10.0;
  const LaneRun run = simulate_lane(square(), {}, {v}, c, 0.0, 12.0, 0.0, 1e9);
  EXPECT_NEAR(run.tracks[0].v_at(12.0), 10.0, 0.3);
  EXPECT_GT(run.tracks[0].s_at(12.0), 80.0);
  // Track interpolation is consistent: s grows by the mean speed over a step.
  const Track& t = run.tracks[0];
  EXPECT_NEAR(t.s_at(5.0 + t.dt) - t.s_at(5.0), 0.5 * (t.v_at(5.0) + t.v_at(5.0 + t.dt)) * t.dt, 1e-9);
}

TEST(Traffic, FollowerNeverRunsIntoASlowLeader) {
  TrafficConfig c;
  LaneVehicle slow, fast;
  slow.s0 = 40.0;
  slow.v_desired = 4.0;
  slow.stops = {{120.0, 6.0}};  // stops for 6 s, then goes on
  fast.s0 = 0.0;
  fast.v_desired = 13.0;
  const LaneRun run = simulate_lane(square(), {}, {slow, fast}, c, 0.0, 60.0, 0.0, 1e9);
  double min_gap = 1e9, min_v = 1e9;
  for (double t = 0; t < 60.0; t += 0.05) {
    min_gap = std::min(min_gap, run.tracks[0].s_at(t) - run.tracks[1].s_at(t) - 4.5);
    if (t > 20 && t < 40) min_v = std::min(min_v, run.tracks[0].v_at(t));
  }
  EXPECT_GT(min_gap, 0.5) << "bumper to bumper gap stays positive";
  EXPECT_LT(min_v, 0.05) << "the leader did stop";
}

TEST(Traffic, RedLightStopsTheVehicleBeforeTheLine) {
  TrafficConfig c;
  TrafficLight light;
  light.s_stop = 100.0;
  light.period = 1000.0;
  light.red = 0.5;  // red for the first 500 s
  LaneVehicle v;
  v.v_desired = 10.0;
  const LaneRun run = simulate_lane(square(), {light}, {v}, c, 0.0, 60.0, 0.0, 1e9);
  const double front = run.tracks[0].s_at(60.0) + 0.5 * v.length;
  EXPECT_LT(front, 100.0);
  EXPECT_GT(front, 95.0);
  EXPECT_LT(run.tracks[0].v_at(60.0), 0.01);
}

TEST(Traffic, EgoStandsUntilReleasedAndTheRunEndsAtItsFinish) {
  TrafficConfig c;
  LaneVehicle ego;
  ego.ego = true;
  ego.s0 = 10.0;
  const LaneRun run = simulate_lane(square(), {}, {ego}, c, -5.0, 600.0, 2.0, 150.0);
  EXPECT_TRUE(run.ego_finished);
  EXPECT_DOUBLE_EQ(run.tracks[0].s_at(1.9), 10.0);
  EXPECT_GE(run.tracks[0].s.back(), 150.0);
  EXPECT_LT(run.t_finish, 60.0);
}

}  // namespace
}  // namespace steadymap::sim
