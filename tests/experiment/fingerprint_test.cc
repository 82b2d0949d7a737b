// Job fingerprints by content: a file rewritten with its size and modification time kept is a changed
// input, a touched one is not; the digest cache of the plan folder is read, keyed by size, mtime,
// ctime and inode, and keeps only digests of files that were not changing when they were read.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "steadymap/experiment/fingerprint.h"
#include "steadymap/formats/io/digest.h"
#include "test_util.h"

namespace steadymap {
namespace {
namespace fs = std::filesystem;

/// A map job reading `input`, its output and the digest cache in `plan_dir`.
ExperimentJob job_reading(const fs::path& input, const fs::path& plan_dir) {
  ExperimentJob job;
  job.id = "map_x";
  job.kind = JobKind::kMap;
  job.argv = {"build", "--traversal", input.string(), "-o", (plan_dir / "m.h5").string()};
  job.output = (plan_dir / "m.h5").string();
  job.plan_dir = plan_dir.string();
  return job;
}

/// Writes `text` over the file in place (same inode) and sets its modification time back.
void rewrite_keeping_mtime(const fs::path& file, const std::string& text) {
  struct stat before {};
  ASSERT_EQ(::stat(file.c_str(), &before), 0);
  {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.write(text.data(), static_cast<std::streamsize>(text.size()));
  }
  const struct timespec times[2] = {before.st_atim, before.st_mtim};
  ASSERT_EQ(::utimensat(AT_FDCWD, file.c_str(), times, 0), 0);
  struct stat after {};
  ASSERT_EQ(::stat(file.c_str(), &after), 0);
  ASSERT_EQ(after.st_size, before.st_size);
  ASSERT_EQ(after.st_mtim.tv_nsec, before.st_mtim.tv_nsec);
  ASSERT_EQ(after.st_mtim.tv_sec, before.st_mtim.tv_sec);
}

std::string hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::string digest_of_text(const std::string& text) { return hex(fnv1a64(text.data(), text.size())); }

/// A cache line for `file` as fingerprint.h describes it, with `digest` and the file's own key
/// unless one field is shifted.
std::string cache_line(const fs::path& file, const std::string& digest, long long ctime_shift = 0, long long inode_shift = 0) {
  struct stat st {};
  EXPECT_EQ(::stat(file.c_str(), &st), 0);
  auto ns = [](const struct timespec& t) { return static_cast<long long>(t.tv_sec) * 1000000000LL + t.tv_nsec; };
  return digest + "\t" + std::to_string(st.st_size) + "\t" + std::to_string(ns(st.st_mtim)) + "\t" +
         std::to_string(ns(st.st_ctim) + ctime_shift) + "\t" + std::to_string(static_cast<long long>(st.st_ino) + inode_shift) + "\t.\n";
}

void write_cache(const fs::path& plan_dir, const fs::path& input, const std::string& lines) {
  const fs::path cache = input_digest_cache_path(plan_dir.string(), input.string());
  fs::create_directories(cache.parent_path());
  test::write_text(cache, "# steadymap input digests 1\t" + fs::absolute(input).lexically_normal().string() + "\n" + lines);
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(ExperimentFingerprint, AScanRewrittenWithItsSizeAndModificationTimeKeptIsAChangedInputATouchedOneIsNot) {
  const fs::path dir = test::scratch_dir("fingerprint_content");
  fs::create_directories(dir / "trav" / "velodyne_left");
  test::write_text(dir / "trav" / "velodyne_left" / "1.bin", "scan one");
  test::write_text(dir / "trav" / "velodyne_left" / "2.bin", "scan two");
  for (const bool cached : {true, false}) {
    ExperimentJob job = job_reading(dir / "trav", dir / "out");
    if (!cached) job.plan_dir.clear();
    const std::string before = job_fingerprint(job);
    rewrite_keeping_mtime(dir / "trav" / "velodyne_left" / "2.bin", cached ? "scan TWO" : "scan 2!!");
    const std::string rewritten = job_fingerprint(job);
    EXPECT_NE(rewritten, before) << "same size and mtime, other bytes; cached: " << cached;
    fs::last_write_time(dir / "trav" / "velodyne_left" / "1.bin", fs::file_time_type::clock::now());
    EXPECT_EQ(job_fingerprint(job), rewritten) << "touched, same bytes; cached: " << cached;
  }
}

TEST(ExperimentFingerprint, TheCacheOfThePlanFolderIsReadAndAChangedCtimeOrInodeHashesTheFileAgain) {
  const fs::path dir = test::scratch_dir("fingerprint_cache");
  const fs::path plan = dir / "out";
  const std::string forged = "00000000deadbeef";
  for (const char* name : {"same", "other_ctime", "other_inode"}) test::write_text(dir / (std::string(name) + ".tum"), name);
  write_cache(plan, dir / "same.tum", cache_line(dir / "same.tum", forged));
  write_cache(plan, dir / "other_ctime.tum", cache_line(dir / "other_ctime.tum", forged, /*ctime_shift=*/-1));
  write_cache(plan, dir / "other_inode.tum", cache_line(dir / "other_inode.tum", forged, 0, /*inode_shift=*/1));

  EXPECT_TRUE(contains(job_fingerprint(job_reading(dir / "same.tum", plan)), forged)) << "the cache is read: its digest is used";
  EXPECT_TRUE(contains(job_fingerprint(job_reading(dir / "other_ctime.tum", plan)), digest_of_text("other_ctime")));
  EXPECT_TRUE(contains(job_fingerprint(job_reading(dir / "other_inode.tum", plan)), digest_of_text("other_inode")));
  // A change of mode changes the ctime only: the file is hashed again.
  fs::permissions(dir / "same.tum", fs::perms::owner_exec, fs::perm_options::add);
  const std::string after_chmod = job_fingerprint(job_reading(dir / "same.tum", plan));
  EXPECT_FALSE(contains(after_chmod, forged)) << after_chmod;
  EXPECT_TRUE(contains(after_chmod, digest_of_text("same")));
}

TEST(ExperimentFingerprint, OnlyDigestsOfFilesThatWereNotChangingWhenReadAreKeptInThePlanFolder) {
  const fs::path dir = test::scratch_dir("fingerprint_cache_kept");
  fs::create_directories(dir / "trav");
  test::write_text(dir / "trav" / "old.bin", "old scan");
  std::this_thread::sleep_for(std::chrono::nanoseconds(kRacyWindowNs) + std::chrono::milliseconds(200));
  test::write_text(dir / "trav" / "fresh.bin", "fresh scan");
  const ExperimentJob job = job_reading(dir / "trav", dir / "out");
  const std::string fingerprint = job_fingerprint(job);
  std::ifstream in(input_digest_cache_path(job.plan_dir, (dir / "trav").string()));
  std::string header, line, rest;
  ASSERT_TRUE(std::getline(in, header));
  EXPECT_EQ(header, "# steadymap input digests 1\t" + fs::absolute(dir / "trav").lexically_normal().string());
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line.substr(0, 16), digest_of_text("old scan"));
  EXPECT_EQ(line.substr(line.rfind('\t') + 1), "old.bin");
  EXPECT_FALSE(std::getline(in, rest)) << "fresh.bin changed less than kRacyWindowNs before it was read: " << rest;
  EXPECT_EQ(job_fingerprint(job), fingerprint);
}

TEST(ExperimentFingerprint, DamagedCacheLinesAreReadOver) {
  const fs::path dir = test::scratch_dir("fingerprint_cache_damaged");
  test::write_text(dir / "a.tum", "a");
  write_cache(dir / "out", dir / "a.tum", "garbage\n" + cache_line(dir / "a.tum", "zzzzzzzzzzzzzzzz") + "0123\t1\n");
  EXPECT_TRUE(contains(job_fingerprint(job_reading(dir / "a.tum", dir / "out")), digest_of_text("a")));
}

}  // namespace
}  // namespace steadymap
