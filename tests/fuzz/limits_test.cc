// Limits: inputs claiming absurd sizes are refused early, with a message, instead of
// exhausting memory. Big files are sparse (ftruncate), so the tests need no disk space.
#include <hdf5.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "formats/sample_archive.h"
#include "steadymap/converters/semantickitti.h"
#include "steadymap/converters/traversal.h"
#include "steadymap/converters/velodyne.h"
#include "steadymap/formats/io/archive.h"
#include "steadymap/formats/core/error.h"
#include "test_util.h"

namespace steadymap {
namespace {

namespace fs = std::filesystem;

/// A sparse file of `bytes` bytes.
void make_sparse(const fs::path& path, std::uint64_t bytes) {
  { std::ofstream(path, std::ios::binary | std::ios::trunc); }
  ASSERT_EQ(::truncate(path.c_str(), static_cast<off_t>(bytes)), 0);
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(Limits, VelodyneBinOfSeveralGigabytesIsRefusedBySize) {
  const fs::path path = test::scratch_dir("limits") / "1547120000000000.bin";
  make_sparse(path, 6ull << 30);  // 6 GiB = 402 M points claimed
  const std::string msg = message_of([&] { (void)read_velodyne_bin(path.string()); });
  EXPECT_NE(msg.find("at most " + std::to_string(16 * kMaxScanPoints) + " bytes, found 6442450944 bytes"),
            std::string::npos)
      << msg;
}

TEST(Limits, SemanticKittiBinAndLabelsOfSeveralGigabytesAreRefusedBySize) {
  const fs::path dir = test::scratch_dir("limits");
  make_sparse(dir / "000000.bin", 5ull << 30);
  make_sparse(dir / "000000.label", 5ull << 30);
  EXPECT_NE(message_of([&] { (void)read_semantickitti_bin((dir / "000000.bin").string()); }).find("at most"),
            std::string::npos);
  EXPECT_NE(message_of([&] { (void)read_labels((dir / "000000.label").string(), 1); }).find("at most"),
            std::string::npos);
}

TEST(Limits, TimestampsListingMillionsOfMissingScansFailsAtTheFirst) {
  const fs::path dir = test::scratch_dir("limits") / "traversal";
  fs::create_directories(dir);
  {
    std::ofstream out(dir / "velodyne_left.timestamps");
    for (std::int64_t i = 0; i < 2000000; ++i) out << 1547120000000000 + 50000 * i << " 1\n";
  }
  const std::string msg = message_of([&] { Traversal t(dir.string()); });
  EXPECT_NE(msg.find("line 1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("1547120000000000"), std::string::npos) << msg;
}

/// Overwrites /index/cell_count[0] of an archive.
void set_first_cell_count(const std::string& path, std::uint64_t value) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const hid_t ds = H5Dopen2(file, "/index/cell_count", H5P_DEFAULT);
  ASSERT_GE(ds, 0);
  const hid_t space = H5Dget_space(ds);
  hsize_t n = 0;
  H5Sget_simple_extent_dims(space, &n, nullptr);
  std::vector<std::uint64_t> counts(n);
  ASSERT_GE(H5Dread(ds, H5T_NATIVE_UINT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, counts.data()), 0);
  counts[0] = value;
  ASSERT_GE(H5Dwrite(ds, H5T_NATIVE_UINT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, counts.data()), 0);
  H5Sclose(space);
  H5Dclose(ds);
  H5Fclose(file);
}

TEST(Limits, ArchiveIndexClaimingTwoToTheFortyCellsIsRefusedAgainstTheDatasetShape) {
  const std::string path = (test::scratch_dir("limits") / "map.h5").string();
  const auto sample = testing::make_sample_archive();
  write_archive(path, sample.metadata, sample.submaps);
  set_first_cell_count(path, std::uint64_t{1} << 40);
  const ArchiveReader reader(path);
  EXPECT_EQ(reader.index()[0].cell_count, std::uint64_t{1} << 40);
  const std::string msg = message_of([&] { (void)reader.load_submap(reader.index()[0].key); });
  EXPECT_NE(msg.find("expected shape (1099511627776, 3)"), std::string::npos) << msg;
}

TEST(Limits, ArchiveIndexCellCountBeyondInt64IsRefusedAtOpen) {
  const std::string path = (test::scratch_dir("limits") / "map.h5").string();
  const auto sample = testing::make_sample_archive();
  write_archive(path, sample.metadata, sample.submaps);
  set_first_cell_count(path, ~std::uint64_t{0});
  const std::string msg = message_of([&] { ArchiveReader reader(path); });
  EXPECT_NE(msg.find("/index/cell_count row 0"), std::string::npos) << msg;
}

}  // namespace
}  // namespace steadymap
