#include <gtest/gtest.h>

#include "steadymap/formats/core/error.h"
#include "steadymap/formats/io/tum.h"
#include "test_util.h"

namespace steadymap {
namespace {

TEST(Tum, RoundTrip) {
  const auto dir = test::scratch_dir("tum_roundtrip");
  Trajectory traj({{1547131046710002, se3_from_xyzrpy(1.5, -2.25, 0.125, 0.01, -0.02, 2.5)},
                   {1547131046759749, se3_from_xyzrpy(2.5, -2.0, 0.0, 0.0, 0.0, -3.0)}});
  write_tum((dir / "t.tum").string(), traj);
  const Trajectory back = read_tum((dir / "t.tum").string());
  ASSERT_EQ(back.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back.poses()[i].stamp_us, traj.poses()[i].stamp_us);
    EXPECT_LT((back.poses()[i].T_world_body.matrix() - traj.poses()[i].T_world_body.matrix()).norm(), 1e-6);
  }
  EXPECT_TRUE(test::no_temporary_files(dir));
}

TEST(Tum, MalformedLineNamesFileAndLine) {
  const auto dir = test::scratch_dir("tum_bad");
  test::write_text(dir / "bad.tum", "# comment\n1.0 0 0 0 0 0 0 1\n2.0 0 0 0 0 0 1\n");
  try {
    read_tum((dir / "bad.tum").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.tum: line 3"), std::string::npos) << e.what();
  }
  test::write_text(dir / "nan.tum", "1.0 nan 0 0 0 0 0 1\n");
  EXPECT_THROW(read_tum((dir / "nan.tum").string()), InputError);
  test::write_text(dir / "unsorted.tum", "2.0 0 0 0 0 0 0 1\n1.0 0 0 0 0 0 0 1\n");
  EXPECT_THROW(read_tum((dir / "unsorted.tum").string()), InputError);
}

}  // namespace
}  // namespace steadymap
