// Golden estimates of both localiser profiles: the paper profile (configs/localizer_paper.yaml)
// and the steadymap profile (the defaults) along the toy world's drive (tests/support/toy_world.h,
// geometry written in the test support, no simulator), from the localize job's uniform start, with
// 1 and 2 threads. Every estimate, status and the final cloud are folded into one digest, which
// must equal the one recorded before the scoring was vectorised: any change of an estimate, by a
// speed-up or otherwise, fails here. A change of the algorithm (a profile change) must record new
// digests and say so (docs/LOCALIZER_PROFILES.md).
//
// How the golden digests were produced: this test (it prints the digests it computes) built from
// commit 881db99, the scoring before its vectorisation, GCC 12, RelWithDebInfo (-O2), x86-64
// baseline. They are digests of IEEE doubles: they hold for any build that does not contract
// a·b + c into an FMA (the x86-64 baseline has none; the localizer's scoring files are compiled
// with -ffp-contract=off).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

#include "steadymap/formats/io/digest.h"
#include "steadymap/localizer/ndt_mcl.h"
#include "steadymap/pipeline/localize_config.h"
#include "test_util.h"
#include "toy_world.h"

namespace steadymap {
namespace {

const std::string kPaper = std::string(STEADYMAP_SOURCE_DIR) + "/configs/localizer_paper.yaml";
constexpr std::size_t kSteps = 160; ///< Updates of each run (the toy drive has 383 poses).

struct Drive {
  std::string archive;
  std::vector<Eigen::Isometry3d> poses, odometry;
  std::vector<std::vector<Eigen::Vector3f>> scans;
};

/// A scratch folder for this process (ctest runs each test as its own process), removed at its end.
struct ProcessScratch {
  std::filesystem::path dir = test::scratch_dir("localizer_golden_" + std::to_string(::getpid()));
  ~ProcessScratch() {
    std::error_code ignored;
    std::filesystem::remove_all(dir, ignored);
  }
};

const Drive& drive() {
  static const ProcessScratch scratch;
  static const Drive d = [] {
    Drive out;
    out.archive = (scratch.dir / "toy.h5").string();
    const test::ToyWorld world = test::make_toy_world();
    test::write_toy_archive(world, out.archive);
    out.poses = test::toy_drive(world);
    out.odometry = test::drifting_odometry(out.poses);
    for (std::size_t k = 0; k < kSteps; ++k) out.scans.push_back(test::simulate_scan(world, out.poses[k], 100 + k));
    return out;
  }();
  return d;
}

template <class T>
void fold(std::uint64_t* h, const T& v) {
  *h = fnv1a64(&v, sizeof v, *h);
}

/// The digest of a run of kSteps updates: per update the pose, z, status, cloud size and whether
/// it resampled; at the end every particle's state and weight.
std::uint64_t run_digest(NdtMclConfig config, std::size_t threads) {
  const Drive& d = drive();
  config.num_threads = threads;
  NdtMcl mcl(config, d.archive);
  mcl.initialize_uniform(d.poses[0], UniformInit{});
  std::uint64_t h = kFnv1a64Offset;
  for (std::size_t k = 0; k < kSteps; ++k) {
    if (k > 0) mcl.predict(d.odometry[k - 1]);
    const LocalizationResult r = mcl.update(d.scans[k]);
    fold(&h, r.pose.x);
    fold(&h, r.pose.y);
    fold(&h, r.pose.yaw);
    fold(&h, r.T_world_vehicle.translation().z());
    fold(&h, static_cast<int>(r.status));
    fold(&h, r.num_particles);
    fold(&h, r.resampled);
  }
  for (const Eigen::Vector3d& p : mcl.particle_states()) fold(&h, p);
  for (double w : mcl.particle_weights()) fold(&h, w);
  return h;
}

void expect_golden(const NdtMclConfig& config, std::uint64_t golden, const char* profile) {
  const std::uint64_t one = run_digest(config, 1), two = run_digest(config, 2);
  std::printf("%s profile: digest %s (1 thread), %s (2 threads)\n", profile, digest_hex(one).c_str(),
              digest_hex(two).c_str());
  EXPECT_EQ(one, two) << profile << ": the thread count changes the estimates";
  EXPECT_EQ(one, golden) << profile << ": the estimates differ from the recorded ones (" << digest_hex(golden) << ")";
}

TEST(LocalizerGolden, PaperProfileGivesTheRecordedEstimatesForAnyThreadCount) {
  expect_golden(load_localize_config(kPaper).mcl, 0xc48371be7f03d62cull, "paper");
}

TEST(LocalizerGolden, SteadymapProfileGivesTheRecordedEstimatesForAnyThreadCount) {
  expect_golden(LocalizeConfig{}.mcl, 0xac6810cce7becfbfull, "steadymap");
}

}  // namespace
}  // namespace steadymap
