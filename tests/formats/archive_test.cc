// Round trip of the map archive: what is written is read back exactly; a mutated copy differs.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include "formats/sample_archive.h"
#include "steadymap/formats/core/error.h"
#include "test_util.h"

namespace steadymap {
namespace {

namespace fs = std::filesystem;

std::map<CellKey, NdtCell> all_cells(const ArchiveReader& reader) {
  std::map<CellKey, NdtCell> out;
  for (const SubmapInfo& info : reader.index()) {
    Submap s = reader.load_submap(info.key);
    for (std::size_t i = 0; i < s.keys.size(); ++i) out[s.keys[i]] = s.cells[i];
  }
  return out;
}

std::map<CellKey, NdtCell> all_cells(const testing::SampleArchive& a) {
  std::map<CellKey, NdtCell> out;
  for (const Submap& s : a.submaps)
    for (std::size_t i = 0; i < s.keys.size(); ++i) out[s.keys[i]] = s.cells[i];
  return out;
}

TEST(Archive, RoundTripKeepsEveryField) {
  const fs::path dir = test::scratch_dir("archive_roundtrip");
  const testing::SampleArchive sample = testing::make_sample_archive();
  const std::string path = (dir / "map.h5").string();
  write_archive(path, sample.metadata, sample.submaps);

  ArchiveReader reader(path);
  EXPECT_EQ(reader.version_major(), 2);
  EXPECT_EQ(reader.version_minor(), 1);
  const ArchiveMetadata& m = reader.metadata();
  EXPECT_DOUBLE_EQ(m.voxel_size, 0.6);
  EXPECT_EQ(m.tiling.size, sample.metadata.tiling.size);
  EXPECT_EQ(m.tiling.origin, sample.metadata.tiling.origin);
  EXPECT_EQ(m.map_classes, ClassSet::static_only());
  EXPECT_EQ(m.georeference.utm_zone, "30U");
  EXPECT_EQ(m.georeference.origin_ned, sample.metadata.georeference.origin_ned);
  EXPECT_EQ(m.georeference.origin_rpy, sample.metadata.georeference.origin_rpy);
  EXPECT_EQ(m.georeference.frame_definition, sample.metadata.georeference.frame_definition);
  ASSERT_EQ(m.sources.size(), 2u);
  EXPECT_EQ(m.sources[0], sample.metadata.sources[0]);
  EXPECT_EQ(m.sources[1], sample.metadata.sources[1]);
  EXPECT_EQ(m.sources[0].content_digest, 0xfedcba9876543210ull);  // all 64 bits kept; 0 stays "unknown"
  EXPECT_EQ(m.extra.at("poses"), "gt");
  EXPECT_DOUBLE_EQ(m.occupancy.hit_log_odds, sample.metadata.occupancy.hit_log_odds);
  EXPECT_EQ(m.gaussian.min_points, sample.metadata.gaussian.min_points);
  EXPECT_FALSE(m.writer_version.empty());

  ASSERT_EQ(reader.index().size(), 4u);
  std::size_t expected_cells = 0;
  for (const Submap& s : sample.submaps) {
    const SubmapInfo* info = reader.find(s.key);
    ASSERT_NE(info, nullptr);
    EXPECT_EQ(info->cell_count, s.cells.size());
    EXPECT_EQ(info->bounds_min, m.tiling.tile_min(s.key));
    EXPECT_EQ(info->bounds_max, m.tiling.tile_min(s.key) + m.tiling.size);
    expected_cells += s.cells.size();
  }
  EXPECT_GT(expected_cells, 200u);
  EXPECT_EQ(reader.total_cells(), expected_cells);
  EXPECT_EQ(all_cells(reader), all_cells(sample));
}

TEST(Archive, MutatedCopyIsNotEqual) {
  const fs::path dir = test::scratch_dir("archive_mutated");
  testing::SampleArchive sample = testing::make_sample_archive();
  const auto original = all_cells(sample);
  sample.submaps[2].cells[5].scatter[4] += 1e-4f;
  write_archive((dir / "mutated.h5").string(), sample.metadata, sample.submaps);
  ArchiveReader reader((dir / "mutated.h5").string());
  EXPECT_NE(all_cells(reader), original);
}

TEST(Archive, SameContentGivesByteIdenticalFiles) {
  const fs::path dir = test::scratch_dir("archive_identical");
  const testing::SampleArchive sample = testing::make_sample_archive();
  write_archive((dir / "a.h5").string(), sample.metadata, sample.submaps);
  std::vector<Submap> reversed(sample.submaps.rbegin(), sample.submaps.rend());
  write_archive((dir / "b.h5").string(), sample.metadata, reversed);
  EXPECT_EQ(test::read_bytes(dir / "a.h5"), test::read_bytes(dir / "b.h5"));
}

TEST(Archive, LazyLookupByPosition) {
  const fs::path dir = test::scratch_dir("archive_lazy");
  const testing::SampleArchive sample = testing::make_sample_archive();
  write_archive((dir / "map.h5").string(), sample.metadata, sample.submaps);
  ArchiveReader reader((dir / "map.h5").string());
  EXPECT_EQ(reader.tile_at({-0.01, 5.0, 0.0}), (TileKey{-1, 0, 0}));
  EXPECT_EQ(reader.tile_at({0.0, 5.0, 0.0}), (TileKey{0, 0, 0}));
  EXPECT_EQ(reader.tile_at({250.0, 450.0, 9.99}), (TileKey{1, 2, 0}));
  EXPECT_EQ(reader.tile_at({250.0, 450.0, 10.0}), (TileKey{1, 2, 1}));
  EXPECT_EQ(reader.find({5, 5, 5}), nullptr);
  EXPECT_THROW(reader.load_submap({5, 5, 5}), InputError);
}

TEST(Archive, WriterRefusesCellsOutsideTheirTile) {
  const fs::path dir = test::scratch_dir("archive_outside");
  testing::SampleArchive sample = testing::make_sample_archive();
  sample.submaps[0].keys[0] = {-5, 0, 20};  // belongs to tile (-1, 0, 0)
  const std::string path = (dir / "map.h5").string();
  EXPECT_THROW(write_archive(path, sample.metadata, sample.submaps), InputError);
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(test::no_temporary_files(dir));
}

TEST(Archive, AbandonedWriterLeavesNothing) {
  const fs::path dir = test::scratch_dir("archive_abandoned");
  const testing::SampleArchive sample = testing::make_sample_archive();
  const std::string path = (dir / "map.h5").string();
  {
    ArchiveWriter writer(path, sample.metadata);
    writer.add_submap(sample.submaps[0]);
  }  // destroyed without commit
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(test::no_temporary_files(dir));
}

TEST(Archive, KilledWriterNeverLeavesAPartialFileAtTheDestination) {
  const fs::path dir = test::scratch_dir("archive_killed");
  const testing::SampleArchive sample = testing::make_sample_archive();
  const std::string path = (dir / "map.h5").string();
  // An old, valid archive at the destination must survive a writer killed half-way.
  write_archive(path, sample.metadata, {sample.submaps[0]});
  const auto before = test::read_bytes(path);
  for (int attempt = 0; attempt < 3; ++attempt) {
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ArchiveWriter writer(path, sample.metadata);
      for (int round = 0;; ++round) {  // keeps writing until killed
        Submap s = sample.submaps[1];
        s.key = {round, 100, 0};
        s.keys.resize(1);
        s.keys[0] = cell_key_of(sample.metadata.tiling.tile_min(s.key) + Eigen::Vector3d(1, 1, 11), 0.6);
        s.cells.resize(1);
        writer.add_submap(s);
      }
    }
    usleep(20000 + attempt * 30000);
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status));
    EXPECT_EQ(test::read_bytes(path), before);
    ArchiveReader reader(path);
    EXPECT_EQ(reader.index().size(), 1u);
  }
}

}  // namespace
}  // namespace steadymap
