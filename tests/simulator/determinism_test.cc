// Same seed and preset → byte-identical files whatever the thread count; another seed differs.
// Plus the INS status spans of a longer traversal and bad configs.
#include <gtest/gtest.h>

#include <cmath>

#include <algorithm>
#include <filesystem>
#include <map>

#include "steadymap/formats/core/error.h"
#include "steadymap/simulator/nav.h"
#include "steadymap/simulator/presets.h"
#include "steadymap/simulator/simulate.h"
#include "test_util.h"

namespace steadymap {
namespace {

namespace fs = std::filesystem;

std::map<std::string, std::vector<char>> all_files(const fs::path& root) {
  std::map<std::string, std::vector<char>> out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.is_regular_file()) out[fs::relative(e.path(), root).string()] = test::read_bytes(e.path());
  }
  return out;
}

sim::SimulationConfig short_config(std::uint64_t seed, int threads) {
  sim::SimulationConfig c = sim::preset_config("test");
  c.seed = seed;
  c.threads = threads;
  c.ego.max_duration = 0.5;
  return c;
}

TEST(Determinism, SameSeedSameBytesWhateverTheThreads) {
  const fs::path a = test::scratch_dir("sim_det_a"), b = test::scratch_dir("sim_det_b"), c = test::scratch_dir("sim_det_c");
  sim::simulate(short_config(5, 1), a.string());
  sim::simulate(short_config(5, 2), b.string());
  sim::simulate(short_config(6, 2), c.string());
  const auto fa = all_files(a), fb = all_files(b), fc = all_files(c);
  ASSERT_GT(fa.size(), 40u);
  ASSERT_EQ(fa.size(), fb.size());
  for (const auto& [name, bytes] : fa) {
    ASSERT_TRUE(fb.count(name)) << name;
    EXPECT_TRUE(bytes == fb.at(name)) << name << " differs between 1 and 2 threads";
  }
  std::size_t same_bins = 0, bins = 0;
  for (const auto& [name, bytes] : fc) {
    if (name.size() > 4 && name.substr(name.size() - 4) == ".bin") {
      ++bins;
      for (const auto& [name_a, bytes_a] : fa) same_bins += bytes_a == bytes;
    }
  }
  EXPECT_GT(bins, 10u);
  EXPECT_EQ(same_bins, 0u) << "another seed gives other scans";
}

// The progress counts the scans of all traversals (the ETA is the whole job's) and names
// the traversal being written; the last call is the whole data set done.
TEST(Determinism, ProgressCountsTheScansOfAllTraversals) {
  const fs::path dir = test::scratch_dir("sim_progress");
  std::vector<sim::SimulationProgress> calls;
  const sim::SimulationSummary s =
      sim::simulate(short_config(5, 2), dir.string(), [&](const sim::SimulationProgress& p) { calls.push_back(p); });
  ASSERT_GE(s.traversals.size(), 2u);
  std::size_t scans = 0;
  for (const auto& t : s.traversals) scans += t.scans;
  ASSERT_FALSE(calls.empty());
  for (std::size_t i = 0; i < calls.size(); ++i) {
    EXPECT_EQ(calls[i].scans_total, scans) << i;
    if (i > 0) {
      EXPECT_GE(calls[i].scans_done, calls[i - 1].scans_done) << i;
    }
  }
  EXPECT_EQ(calls.back().scans_done, scans);
  const std::string n = std::to_string(s.traversals.size());
  EXPECT_EQ(calls.back().detail, n + "/" + n + " " + s.traversals.back().name);
  EXPECT_EQ(calls.front().detail, "1/" + n + " " + s.traversals.front().name);
  const auto first_done = std::find_if(calls.begin(), calls.end(), [&](const auto& p) { return p.scans_done == s.traversals[0].scans; });
  ASSERT_NE(first_done, calls.end()) << "one call when the first traversal is complete";
  EXPECT_EQ(first_done->detail, "1/" + n + " " + s.traversals.front().name);
}

TEST(NavFiles, LongerTraversalsHaveSpansThatAreNotGood) {
  sim::SimulationConfig c = sim::preset_config("tiny");
  c.ego.max_duration = 25.0;
  const sim::Town town = sim::build_town(c.town, c.seed);
  const sim::Traversal trav(town, c, sim::traversal_specs(c).front());
  const sim::NavFiles nav = sim::make_nav_files(trav, c.nav, 11);
  EXPECT_GT(nav.ins_not_good, 10);
  EXPECT_LT(nav.ins_not_good, nav.ins_rows / 5);
  EXPECT_NE(nav.ins_csv.find("INS_HIGH_VARIANCE"), std::string::npos);
  EXPECT_EQ(nav.ins_csv.find("INS_SOLUTION_GOOD", 0), nav.ins_csv.find('\n') + 21) << "the first row is good";
  EXPECT_NEAR(nav.ins_rows, 50 * 26.2, 60) << "50 Hz from 1 s before to 0.2 s after the recording";
}

TEST(Presets, BudgetsAndSchedules) {
  sim::SimulationConfig paper = sim::preset_config("paper");
  ASSERT_EQ(paper.schedule.size(), 9u);
  std::vector<int> days;
  for (const auto& e : paper.schedule) days.push_back(e.day);
  EXPECT_EQ(days, (std::vector<int>{0, 0, 1, 2, 4, 5, 7, 8, 8}));
  EXPECT_TRUE(paper.schedule[0].mapping);
  EXPECT_FALSE(paper.schedule[1].mapping);
  EXPECT_TRUE(paper.schedule[7].mapping);
  EXPECT_FALSE(paper.schedule[8].mapping);
  const sim::Town town = sim::build_town(paper.town, paper.seed);
  EXPECT_GT(town.route.length(), 1500.0);
  EXPECT_LT(town.route.length(), 3000.0);
  const sim::SimulationConfig demo = sim::preset_config("demo");
  EXPECT_EQ(demo.schedule.size(), 5u);
  const sim::Town demo_town = sim::build_town(demo.town, demo.seed);
  EXPECT_GT(demo_town.route.length(), 380.0);
  EXPECT_LT(demo_town.route.length(), 600.0);
  sim::SimulationConfig tiny = sim::preset_config("tiny");
  sim::set_days(&tiny, 3);
  EXPECT_EQ(tiny.schedule.size(), 3u);
  EXPECT_THROW(sim::preset_config("huge"), InputError);
  sim::SimulationConfig bad = sim::preset_config("test");
  bad.lidar.firing_decimation = 0;
  EXPECT_THROW(sim::simulate(bad, test::scratch_dir("sim_bad").string()), InputError);
  bad = sim::preset_config("test");
  bad.town.route = {{1, 1}, {2, 2}, {1, 2}, {2, 1}};  // diagonal: not a street
  EXPECT_THROW(sim::simulate(bad, test::scratch_dir("sim_bad").string()), InputError);
  EXPECT_THROW(sim::set_days(&paper, 1), InputError);
}

// Every solid of every preset's town stands on the town's land, with finite coordinates and a
// sensible size (a street object placed from a dangling expression once stood at 1e200 m).
TEST(Presets, EveryPrimitiveStandsOnTheTownsLand) {
  for (const std::string& name : sim::preset_names()) {
    const sim::SimulationConfig c = sim::preset_config(name);
    const sim::Town town = sim::build_town(c.town, c.seed);
    ASSERT_GT(town.primitives.size(), 100u) << name;
    Eigen::Vector2d grid_min = Eigen::Vector2d::Constant(-c.town.margin), grid_max = Eigen::Vector2d::Constant(c.town.margin);
    for (double w : c.town.block_x) grid_max.x() += w;
    for (double w : c.town.block_y) grid_max.y() += w;
    for (std::size_t k = 0; k < town.primitives.size(); ++k) {
      const sim::Primitive& p = town.primitives[k];
      ASSERT_TRUE(std::isfinite(p.cx) && std::isfinite(p.cy) && std::isfinite(p.z_top) && std::isfinite(p.z_bottom))
          << name << " primitive " << k;
      // On the grid's land (frame G: the blocks and the margin round them), carried back from L.
      const Eigen::Vector2d g = town.bend.to_grid({p.cx, p.cy});
      EXPECT_TRUE(g.x() >= grid_min.x() && g.x() <= grid_max.x() && g.y() >= grid_min.y() && g.y() <= grid_max.y())
          << name << " primitive " << k << " (semantic " << p.surface.semantic << ") at " << g.transpose() << " in G";
      EXPECT_LT(p.footprint_radius(), 100.0) << name << " primitive " << k;
      EXPECT_LT(p.z_top, p.z_bottom) << name << " primitive " << k << " (z down: top above bottom)";
    }
    for (const sim::ParkingBay& bay : town.bays) {
      const Eigen::Vector2d g = town.bend.to_grid(bay.centre);
      EXPECT_TRUE(g.x() >= grid_min.x() && g.x() <= grid_max.x() && g.y() >= grid_min.y() && g.y() <= grid_max.y())
          << name << " bay at " << bay.centre.transpose();
    }
  }
}

}  // namespace
}  // namespace steadymap
