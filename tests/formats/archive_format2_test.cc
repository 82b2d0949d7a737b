// Format 2: the digest and the superblock checksum against reference vectors, what the
// writer produces (digests, checksummed superblock, no global heap, every dataset described),
// format 1 archives still read, and migrate keeps every cell.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <map>

#include "formats/sample_archive.h"
#include "formats/whole_map.h"
#include "steadymap/formats/io/archive_check.h"
#include "steadymap/formats/io/archive_migrate.h"
#include "steadymap/formats/io/digest.h"
#include "steadymap/formats/core/error.h"
#include "test_util.h"

namespace steadymap {
namespace {

namespace fs = std::filesystem;

/// The format 1 sample: tests/formats/sample_archive.h written by the format 1 writer (commit 169fbf6).
std::string sample_v1() { return std::string(STEADYMAP_SOURCE_DIR) + "/tests/formats/data/sample_v1.h5"; }

std::string write_sample(const fs::path& dir) {
  const testing::SampleArchive sample = testing::make_sample_archive();
  const std::string path = (dir / "sample.h5").string();
  write_archive(path, sample.metadata, sample.submaps);
  return path;
}

std::map<CellKey, NdtCell> cells_by_key(const std::vector<Submap>& submaps) {
  std::map<CellKey, NdtCell> out;
  for (const Submap& s : submaps)
    for (std::size_t i = 0; i < s.keys.size(); ++i) out[s.keys[i]] = s.cells[i];
  return out;
}

TEST(Digest, Fnv1a64ReferenceVectors) {
  EXPECT_EQ(fnv1a64("", 0), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a64("a", 1), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a64("foobar", 6), 0x85944171f73967e8ull);
  EXPECT_EQ(fnv1a64("bar", 3, fnv1a64("foo", 3)), 0x85944171f73967e8ull);  // continues
  EXPECT_EQ(digest_hex(0x85944171f73967e8ull), "0x85944171f73967e8");
}

TEST(Digest, SubmapDigestKnownAnswer) {
  // Two cells given out of key order; the digest is over the sorted rows. The expected value is
  // FNV-1a 64 of the 136 little-endian bytes cell_key | n | mean_offset | scatter | log_odds |
  // class_points, computed with numpy (tobytes) and a 5-line Python FNV-1a.
  Submap s;
  s.key = {0, 0, 0};
  NdtCell a;
  a.n = 7, a.log_odds = 0.5f, a.mean = {0.1f, -0.2f, 0.25f}, a.scatter = {1, 0.5f, 0.25f, 2, 0.125f, 3}, a.class_points = {7, 0, 0};
  NdtCell b;
  b.log_odds = -1.5f;
  s.keys = {{1, 2, 3}, {0, 5, 1}};
  s.cells = {a, b};
  EXPECT_EQ(submap_digest(s), 0x8346374b4f61dbb6ull);
  s.cells[0].scatter[5] = std::nextafter(3.0f, 4.0f);  // one ulp of one value changes it
  EXPECT_NE(submap_digest(s), 0x8346374b4f61dbb6ull);
}

TEST(Superblock, Lookup3ReferenceVectors) {
  // Bob Jenkins' lookup3.c self-test (driver5) values of hashlittle().
  EXPECT_EQ(lookup3_checksum("", 0, 0), 0xdeadbeefu);
  EXPECT_EQ(lookup3_checksum("", 0, 0xdeadbeef), 0xbd5b7ddeu);
  EXPECT_EQ(lookup3_checksum("Four score and seven years ago", 30, 0), 0x17770551u);
  EXPECT_EQ(lookup3_checksum("Four score and seven years ago", 30, 1), 0xcd628161u);
}

TEST(Superblock, FormatTwoHasAChecksummedVersion3SuperblockFormatOneVersion0) {
  const std::string path = write_sample(test::scratch_dir("superblock"));
  const SuperblockCheck v2 = check_superblock(path);
  EXPECT_TRUE(v2.problem.empty()) << v2.problem;
  EXPECT_EQ(v2.version, 3);
  EXPECT_EQ(v2.eof_address, fs::file_size(path));
  const SuperblockCheck v1 = check_superblock(sample_v1());
  EXPECT_TRUE(v1.problem.empty()) << v1.problem;
  EXPECT_EQ(v1.version, 0);
  EXPECT_EQ(v1.eof_address, fs::file_size(sample_v1()));
}

TEST(Superblock, DamageIsFoundBeforeLibhdf5ParsesTheFile) {
  const fs::path dir = test::scratch_dir("superblock_damage");
  const auto good = test::read_bytes(write_sample(dir));
  auto flipped = good;
  flipped[30] ^= 0x10;  // a byte of the end-of-file address, covered by the checksum
  test::write_bytes(dir / "flipped.h5", flipped);
  EXPECT_NE(check_superblock((dir / "flipped.h5").string()).problem.find("superblock checksum"), std::string::npos);
  auto v1 = test::read_bytes(sample_v1());
  v1[24 + 16 + 2] ^= 0x02;  // version 0 keeps no checksum: its end-of-file address now exceeds the file
  test::write_bytes(dir / "eof.h5", v1);
  const SuperblockCheck eof = check_superblock((dir / "eof.h5").string());
  EXPECT_NE(eof.problem.find("end-of-file address"), std::string::npos) << eof.problem;
  EXPECT_NE(eof.problem.find("beyond the file's 114392 bytes"), std::string::npos) << eof.problem;
  test::write_bytes(dir / "empty.h5", {});
  EXPECT_FALSE(check_superblock((dir / "empty.h5").string()).signature_found);
  EXPECT_FALSE(check_superblock((dir / "none.h5").string()).readable);
}

TEST(Format2, WritesDigestsTrueScalarsAndNoGlobalHeap) {
  const std::string path = write_sample(test::scratch_dir("format2"));
  const testing::SampleArchive sample = testing::make_sample_archive();
  const ArchiveReader reader(path);
  EXPECT_EQ(reader.version_major(), 2);
  EXPECT_EQ(reader.version_minor(), 1);
  for (const Submap& s : sample.submaps) {
    ASSERT_NE(reader.find(s.key), nullptr);
    EXPECT_EQ(reader.find(s.key)->digest, submap_digest(s));
  }
  const auto bytes = test::read_bytes(path);
  const std::string gcol = "GCOL";  // a global heap collection's signature: variable-length data
  EXPECT_EQ(std::search(bytes.begin(), bytes.end(), gcol.begin(), gcol.end()), bytes.end());
  const ArchiveWalk walk = walk_archive(path);
  EXPECT_TRUE(walk.issues.empty()) << walk.issues[0].where << ": " << walk.issues[0].what;
  EXPECT_EQ(walk.datasets_read, 4u + 5u + 6u * sample.submaps.size());  // sources, index, cells
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t group = H5Gopen2(f, "parameters", H5P_DEFAULT);
  const hid_t attr = H5Aopen(group, "voxel_size", H5P_DEFAULT);
  const hid_t space = H5Aget_space(attr);
  EXPECT_EQ(H5Sget_simple_extent_type(space), H5S_SCALAR);
  H5Sclose(space), H5Aclose(attr), H5Gclose(group), H5Fclose(f);
}

TEST(Format2, ManySubmapsAndProvenanceEntriesStayInCheckedObjectHeaders) {
  // HDF5's default keeps at most 8 links / attributes in the object header and moves more to a
  // fractal heap and a B-tree ("dense" storage): structures whose corruption crashes libhdf5.
  testing::SampleArchive sample = testing::make_sample_archive();
  for (int i = 0; i < 40; ++i) sample.metadata.extra["note_" + std::to_string(i)] = "value " + std::to_string(i);
  std::vector<Submap> submaps;
  for (int i = 0; i < 40; ++i) {
    Submap s;
    s.key = {i, 3, 0};
    s.keys = {cell_key_of(sample.metadata.tiling.tile_min(s.key) + Eigen::Vector3d(1, 1, 11), 0.6)};
    s.cells.resize(1);
    submaps.push_back(s);
  }
  const std::string path = (test::scratch_dir("format2_compact") / "many.h5").string();
  write_archive(path, sample.metadata, submaps);
  const auto bytes = test::read_bytes(path);
  for (const std::string signature : {"FRHP", "FHDB", "FHIB", "BTHD", "BTLF", "TREE", "HEAP", "GCOL"}) {
    EXPECT_EQ(std::search(bytes.begin(), bytes.end(), signature.begin(), signature.end()), bytes.end()) << signature;
  }
  EXPECT_EQ(ArchiveReader(path).index().size(), 40u);
  EXPECT_EQ(ArchiveReader(path).metadata().extra.size(), 41u);
}

TEST(Format2, WalkNamesADatasetWithoutUnits) {
  const fs::path dir = test::scratch_dir("format2_walk");
  const std::string path = write_sample(dir);
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t ds = H5Dopen2(f, "submaps/0_0_0/scatter", H5P_DEFAULT);
  H5Adelete(ds, "units");
  H5Dclose(ds), H5Fclose(f);
  const ArchiveWalk walk = walk_archive(path);
  ASSERT_EQ(walk.issues.size(), 1u);
  EXPECT_EQ(walk.issues[0].where, "/submaps/0_0_0/scatter");
  EXPECT_NE(walk.issues[0].what.find("'units'"), std::string::npos);
}

TEST(Format1, SampleStillReadsCellForCell) {
  const testing::SampleArchive sample = testing::make_sample_archive();
  const testing::WholeMap v1 = testing::read_whole_map(sample_v1());
  EXPECT_EQ(v1.major, 1);
  ArchiveMetadata without_digests = sample.metadata;  // format 1 predates /sources/content_digest
  for (SourceTraversal& s : without_digests.sources) s.content_digest = 0;
  EXPECT_EQ(testing::metadata_difference(v1.metadata, without_digests, true), "");
  for (const SubmapInfo& info : v1.index) EXPECT_FALSE(info.digest.has_value());
  EXPECT_EQ(cells_by_key(v1.submaps), cells_by_key(sample.submaps));
  EXPECT_TRUE(walk_archive(sample_v1()).issues.empty());
}

TEST(Migrate, Format1ToFormat2KeepsEveryCellAndTheMetadata) {
  const fs::path dir = test::scratch_dir("migrate");
  const std::string out = (dir / "v2.h5").string();
  const MigrateResult r = migrate_archive(sample_v1(), out);
  EXPECT_EQ(r.from_major, 1);
  EXPECT_EQ(r.submaps, 4u);
  const testing::WholeMap v1 = testing::read_whole_map(sample_v1()), v2 = testing::read_whole_map(out);
  EXPECT_EQ(v2.major, 2);
  EXPECT_EQ(testing::map_difference(v1, v2, true), "");
  EXPECT_EQ(v2.metadata.extra.at("migrated_from"), "steadymap-ndtom 1.0, written by " + v1.metadata.writer_version);
  for (std::size_t i = 0; i < v2.index.size(); ++i) EXPECT_EQ(v2.index[i].digest, submap_digest(v2.submaps[i]));
  // Migrating again (2 -> 2) changes nothing but the provenance note.
  const std::string again = (dir / "v2_again.h5").string();
  migrate_archive(out, again);
  EXPECT_EQ(testing::map_difference(v2, testing::read_whole_map(again), true), "");
}

TEST(Migrate, RefusesABadInputAndWritesNothing) {
  const fs::path dir = test::scratch_dir("migrate_bad");
  test::write_text(dir / "text.h5", "not an archive\n");
  EXPECT_THROW(migrate_archive((dir / "text.h5").string(), (dir / "out.h5").string()), InputError);
  EXPECT_FALSE(fs::exists(dir / "out.h5"));
}

TEST(Identify, SaysWhatAFileIs) {
  const fs::path dir = test::scratch_dir("identify");
  EXPECT_EQ(identify_archive(write_sample(dir)).kind, ArchiveKind::archive);
  EXPECT_EQ(identify_archive(sample_v1()).kind, ArchiveKind::archive);
  EXPECT_EQ(identify_archive((dir / "none.h5").string()).kind, ArchiveKind::missing);
  test::write_text(dir / "text.h5", "not an archive\n");
  EXPECT_EQ(identify_archive((dir / "text.h5").string()).kind, ArchiveKind::not_hdf5);
  const hid_t f = H5Fcreate((dir / "other.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  H5Fclose(f);
  const ArchiveIdentity other = identify_archive((dir / "other.h5").string());
  EXPECT_EQ(other.kind, ArchiveKind::not_an_archive);
  EXPECT_NE(other.message.find("not a steadymap map archive"), std::string::npos) << other.message;
}

}  // namespace
}  // namespace steadymap
