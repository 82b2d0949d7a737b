// `steadymap verify` as a library call: a clean archive is clean, damage is named with
// its place, files that are not archives are unreadable, and flipping any byte of a small format-2
// archive gives either a report of damage or the unchanged map.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "formats/byte_flip.h"
#include "formats/chunk_flip.h"
#include "formats/sample_archive.h"
#include "formats/whole_map.h"
#include "steadymap/inspectors/verify.h"
#include "test_util.h"

namespace steadymap {
namespace {

namespace fs = std::filesystem;

std::string source(const std::string& relative) { return std::string(STEADYMAP_SOURCE_DIR) + "/" + relative; }

/// The first problem whose place contains `where`, or nullptr.
const VerifyProblem* problem_at(const VerifyReport& r, const std::string& where) {
  for (const VerifyProblem& p : r.problems)
    if (p.where.find(where) != std::string::npos) return &p;
  return nullptr;
}

TEST(Verify, CleanArchivesAreClean) {
  const fs::path dir = test::scratch_dir("verify_clean");
  const testing::SampleArchive sample = testing::make_sample_archive();
  write_archive((dir / "map.h5").string(), sample.metadata, sample.submaps);
  const VerifyReport r = verify_archive((dir / "map.h5").string());
  EXPECT_EQ(r.status, VerifyStatus::clean) << verify_to_text(r);
  EXPECT_EQ(r.exit_code(), 0);
  EXPECT_EQ(r.version_major, 2);
  EXPECT_EQ(r.submaps_checked, 4u);
  EXPECT_EQ(r.digests_checked, 4u);
  EXPECT_EQ(r.datasets_read, 4u + 5u + 24u);  // /sources (name, stamps, content digest), /index, 4 submaps x 6
  EXPECT_GT(r.cells_checked, 200u);
  const VerifyReport v1 = verify_archive(source("tests/formats/data/sample_v1.h5"));
  EXPECT_EQ(v1.status, VerifyStatus::clean) << verify_to_text(v1);
  EXPECT_EQ(v1.version_major, 1);
  EXPECT_EQ(v1.digests_checked, 0u);
  EXPECT_NE(verify_to_text(v1).find("format 1 has no metadata checksums"), std::string::npos);
}

TEST(Verify, DamagedValuesAreNamedWithTheirPlace) {
  const fs::path dir = test::scratch_dir("verify_damaged");
  testing::SampleArchive sample = testing::make_sample_archive();
  Submap& s = sample.submaps[3];  // tile (1, 2, 0)
  s.cells[2].mean[1] = std::numeric_limits<float>::quiet_NaN();
  s.cells[4].scatter[0] = -1.0f;  // n >= 5: a covariance that is not positive semi-definite
  s.cells[5].class_points = {s.cells[5].n, 1, 0};  // class E in a static map, and more than n
  write_archive((dir / "map.h5").string(), sample.metadata, sample.submaps);
  const VerifyReport r = verify_archive((dir / "map.h5").string());
  EXPECT_EQ(r.status, VerifyStatus::damaged);
  EXPECT_EQ(r.exit_code(), 1);
  EXPECT_EQ(r.problem_count, 4u) << verify_to_text(r);
  const std::pair<int, const char*> expected[] = {{2, "non-finite"}, {4, "not positive semi-definite"}, {5, "class E"}};
  for (const auto& [i, what] : expected) {
    const CellKey& k = s.keys[i];
    const std::string cell = "(cell " + std::to_string(k.x) + ", " + std::to_string(k.y) + ", " + std::to_string(k.z) + ")";
    const VerifyProblem* p = problem_at(r, cell);
    ASSERT_NE(p, nullptr) << cell << "\n" << verify_to_text(r);
    EXPECT_EQ(p->where.rfind("/submaps/1_2_0 row ", 0), 0u) << p->where;
    EXPECT_NE(p->what.find(what), std::string::npos) << p->what;
  }
  EXPECT_NE(verify_to_json(r).find("\"status\": \"damaged\""), std::string::npos);
}

TEST(Verify, AFlippedChunkByteIsAChecksumErrorOfThatDataset) {
  const fs::path dir = test::scratch_dir("verify_chunk");
  const testing::SampleArchive sample = testing::make_sample_archive();
  const std::string good = (dir / "map.h5").string();
  write_archive(good, sample.metadata, sample.submaps);
  const auto bytes = testing::flip_in_first_chunk(good, "submaps/-1_0_0/scatter", 0x20);
  test::write_bytes(dir / "flipped.h5", bytes);
  const VerifyReport r = verify_archive((dir / "flipped.h5").string());
  EXPECT_EQ(r.status, VerifyStatus::damaged);
  const VerifyProblem* walk = problem_at(r, "/submaps/-1_0_0/scatter");
  ASSERT_NE(walk, nullptr) << verify_to_text(r);
  EXPECT_NE(walk->what.find("checksum (Fletcher-32)"), std::string::npos) << walk->what;
  EXPECT_EQ(r.submaps_checked, 3u);  // the other three submaps are read and checked
}

TEST(Verify, FilesThatAreNotArchivesAreUnreadable) {
  const fs::path dir = test::scratch_dir("verify_unreadable");
  test::write_text(dir / "text.h5", "not HDF5\n");
  for (const std::string& path : {(dir / "text.h5").string(), (dir / "missing.h5").string()}) {
    const VerifyReport r = verify_archive(path);
    EXPECT_EQ(r.status, VerifyStatus::unreadable);
    EXPECT_EQ(r.exit_code(), 2);
    ASSERT_EQ(r.problems.size(), 1u);
    EXPECT_NE(verify_to_text(r).find(path + ": unreadable"), std::string::npos);
  }
}

TEST(Verify, EveryFlippedByteOfAFormat2ArchiveIsReportedOrHarmless) {
  // The 11 KB fuzz seed (2 submaps of 6 cells): the first 512 bytes and 4000 more drawn with a
  // seed (every offset: NdtMapView's test, and this one once: 1047 harmless, 10390 damaged, 8
  // unreadable of 11445). A flip that verify calls clean must leave the map as it was (bytes HDF5
  // never reads, e.g. free space in an object header).
  const std::string seed = source("tests/fuzz/corpus/archive/small_v2.h5");
  const testing::WholeMap original = testing::read_whole_map(seed);
  const auto bytes = test::read_bytes(seed);
  const std::string path = (test::scratch_dir("verify_flips") / "flipped.h5").string();
  std::size_t clean = 0, damaged = 0, unreadable = 0;
  testing::for_each_flip(bytes, path, testing::flip_offsets(bytes.size(), 2000, 4000, 7), [&](std::size_t offset) {
    const VerifyReport r = verify_archive(path);
    if (r.status == VerifyStatus::clean) {
      ++clean;
      EXPECT_EQ(testing::map_difference(testing::read_whole_map(path), original), "") << "offset " << offset;
    } else {
      ++(r.status == VerifyStatus::damaged ? damaged : unreadable);
      EXPECT_GT(r.problem_count, 0u) << "offset " << offset;
    }
  });
  std::cout << clean + damaged + unreadable << " flips: " << clean << " harmless, " << damaged << " damaged, " << unreadable
            << " unreadable\n";
  EXPECT_EQ(clean + damaged + unreadable, 4512u);
  EXPECT_GT(damaged, 4512u / 2);
}

}  // namespace
}  // namespace steadymap
