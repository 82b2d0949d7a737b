// Bad archives give specific InputErrors naming the file and the object, never a crash.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <vector>

#include "formats/chunk_flip.h"
#include "formats/sample_archive.h"
#include "steadymap/formats/core/error.h"
#include "test_util.h"

namespace steadymap {
namespace {

namespace fs = std::filesystem;

class ArchiveErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_dir(std::string("archive_errors_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    good_ = (dir_ / "good.h5").string();
    const testing::SampleArchive sample = testing::make_sample_archive();
    write_archive(good_, sample.metadata, sample.submaps);
  }
  /// Copies the good archive, lets `edit` change it through the HDF5 C API, returns the path.
  std::string edited_copy(const std::string& name, const std::function<void(hid_t)>& edit) {
    const std::string path = (dir_ / name).string();
    fs::copy_file(good_, path, fs::copy_options::overwrite_existing);
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    edit(f);
    H5Fclose(f);
    return path;
  }
  /// Expects opening and reading every submap to throw an InputError whose message holds all `parts`.
  static void expect_error(const std::string& path, const std::vector<std::string>& parts) {
    try {
      ArchiveReader reader(path);
      for (const SubmapInfo& s : reader.index()) reader.load_submap(s.key);
      FAIL() << "no error for " << path;
    } catch (const InputError& e) {
      for (const std::string& part : parts) EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  }
  fs::path dir_;
  std::string good_;
};

TEST_F(ArchiveErrors, MissingFile) { expect_error((dir_ / "nope.h5").string(), {"nope.h5", "cannot open"}); }

TEST_F(ArchiveErrors, NotHdf5) {
  test::write_text(dir_ / "text.h5", "this is not an archive\n");
  expect_error((dir_ / "text.h5").string(), {"text.h5", "HDF5"});
}

TEST_F(ArchiveErrors, TruncatedFile) {
  auto bytes = test::read_bytes(good_);
  bytes.resize(bytes.size() / 2);
  test::write_bytes(dir_ / "truncated.h5", bytes);
  expect_error((dir_ / "truncated.h5").string(), {"truncated.h5"});
}

TEST_F(ArchiveErrors, UnknownMajorVersion) {
  const std::string path = edited_copy("v3.h5", [](hid_t f) {
    const hid_t a = H5Aopen(f, "format_version", H5P_DEFAULT);
    const long long v[2] = {3, 0};
    H5Awrite(a, H5T_NATIVE_LLONG, v);
    H5Aclose(a);
  });
  expect_error(path, {"v3.h5", "format_version", "expected major version 1 to 2, found 3.0"});
}

TEST_F(ArchiveErrors, ChangedCellFailsTheSubmapDigest) {
  // HDF5 rewrites the chunk and its Fletcher-32 checksum: only the digest notices.
  const std::string path = edited_copy("changed.h5", [](hid_t f) {
    const hid_t ds = H5Dopen2(f, "submaps/0_-1_0/log_odds", H5P_DEFAULT);
    const hid_t space = H5Dget_space(ds);
    std::vector<float> values(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    H5Dread(ds, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    values[0] = -3.0f;
    H5Dwrite(ds, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    H5Sclose(space);
    H5Dclose(ds);
  });
  expect_error(path, {"changed.h5", "/submaps/0_-1_0", "expected the digest 0x", "found 0x", "changed or corrupted"});
}

TEST_F(ArchiveErrors, WrongFormatName) {
  const std::string path = edited_copy("other.h5", [](hid_t f) { H5Adelete(f, "format"); });
  expect_error(path, {"other.h5", "'format'", "missing"});
}

TEST_F(ArchiveErrors, MissingDataset) {
  const std::string path = edited_copy("missing.h5", [](hid_t f) { H5Ldelete(f, "submaps/0_-1_0/scatter", H5P_DEFAULT); });
  expect_error(path, {"missing.h5", "submaps/0_-1_0/scatter", "missing dataset"});
}

TEST_F(ArchiveErrors, WrongShape) {
  const std::string path = edited_copy("shape.h5", [](hid_t f) {
    H5Ldelete(f, "submaps/1_2_0/mean_offset", H5P_DEFAULT);
    const hsize_t dims[2] = {4, 2};
    const hid_t space = H5Screate_simple(2, dims, nullptr);
    const hid_t ds = H5Dcreate2(f, "submaps/1_2_0/mean_offset", H5T_IEEE_F32LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dclose(ds);
    H5Sclose(space);
  });
  expect_error(path, {"shape.h5", "submaps/1_2_0/mean_offset", "expected shape (", ", 3)", "found (4, 2)"});
}

TEST_F(ArchiveErrors, WrongType) {
  const std::string path = edited_copy("type.h5", [](hid_t f) {
    H5Ldelete(f, "submaps/0_0_0/log_odds", H5P_DEFAULT);
    const hsize_t dims[1] = {3};
    const hid_t space = H5Screate_simple(1, dims, nullptr);
    const hid_t ds = H5Dcreate2(f, "submaps/0_0_0/log_odds", H5T_STD_I32LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dclose(ds);
    H5Sclose(space);
  });
  expect_error(path, {"type.h5", "submaps/0_0_0/log_odds", "expected float data, found integer"});
}

TEST_F(ArchiveErrors, FlippedByteInAChunkFailsTheChecksum) {
  // Flip a byte in the middle of one dataset's chunk.
  const auto bytes = testing::flip_in_first_chunk(good_, "submaps/0_0_0/mean_offset", 0x5a);
  test::write_bytes(dir_ / "flipped.h5", bytes);
  expect_error((dir_ / "flipped.h5").string(), {"flipped.h5", "submaps/0_0_0/mean_offset", "checksum"});
}

}  // namespace
}  // namespace steadymap
