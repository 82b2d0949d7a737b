// The two localiser profiles: configs/localizer_paper.yaml turns every steadymap
// addition to NDT-MCL off and keeps the paper's settings; the default profile keeps them all on.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "steadymap/pipeline/localize_config.h"

namespace steadymap {
namespace {

const std::string kPaper = std::string(STEADYMAP_SOURCE_DIR) + "/configs/localizer_paper.yaml";

TEST(LocalizerProfiles, PaperProfileHasEveryAdditionOff) {
  const NdtMclConfig c = load_localize_config(kPaper).mcl;
  const std::vector<AdditionSwitch> additions = steadymap_additions(c);
  EXPECT_EQ(additions.size(), 11u);
  for (const AdditionSwitch& a : additions) EXPECT_FALSE(a.on) << a.name << " is on in the paper profile (" << a.off << ")";
  // Each switch by its field, so that a renamed or re-wired switch is noticed here.
  EXPECT_FALSE(c.refinement.enabled);
  EXPECT_FALSE(c.refinement.shift_particles);
  EXPECT_EQ(c.refinement.max_correction_z, 0.0);
  EXPECT_FALSE(c.refinement.ground_height_while_lost);
  EXPECT_LE(c.search_particles, c.num_particles);
  EXPECT_FALSE(c.measurement.coarse_until_converged);
  EXPECT_EQ(c.map.coarse_factor, 1);
  EXPECT_FALSE(c.roughening.enabled);
  EXPECT_FALSE(c.resampling.every_update_while_searching);
  EXPECT_FALSE(c.status.recovery_enabled);
  EXPECT_EQ(c.measurement.max_scan_cells, 0u);
  EXPECT_EQ(c.measurement.shared_rotation_max_yaw_std, 0.0);
}

TEST(LocalizerProfiles, PaperProfileKeepsThePapersSettings) {
  const NdtMclConfig c = load_localize_config(kPaper).mcl;
  // Table II, read as NdtMclConfig documents it.
  EXPECT_EQ(c.motion.x.trans_coeff, 0.100);
  EXPECT_EQ(c.motion.y.trans_coeff, 0.050);
  EXPECT_EQ(c.motion.yaw.trans_coeff, 0.001);
  EXPECT_EQ(c.motion.x.yaw_coeff, 0.05);
  EXPECT_EQ(c.motion.y.yaw_coeff, 0.05);
  EXPECT_EQ(c.motion.yaw.yaw_coeff, 0.05);
  EXPECT_EQ(c.measurement.model, ScoreModel::kD2dNdtMcl);
  EXPECT_EQ(c.measurement.neighbours, MapNeighbours::kContaining);
  EXPECT_EQ(c.resampling.ess_fraction, 0.5);
  EXPECT_EQ(c.num_particles, 2000u);  // chosen from the particle sweep (the file says why)
  // The ±20 m × [0, 2π) start is the localize job's default (LocalizeOptions), not a config key.
  const UniformInit u;
  EXPECT_EQ(u.half_extent, 20.0);
  EXPECT_EQ(u.yaw_min, 0.0);
  EXPECT_DOUBLE_EQ(u.yaw_max, 2.0 * 3.141592653589793);
}

TEST(LocalizerProfiles, DefaultProfileHasEveryAdditionOnWithDistinctNames) {
  std::set<std::string> names;
  for (const AdditionSwitch& a : steadymap_additions(NdtMclConfig{})) {
    EXPECT_TRUE(a.on) << a.name;
    EXPECT_TRUE(names.insert(a.name).second) << a.name;
  }
}

}  // namespace
}  // namespace steadymap
