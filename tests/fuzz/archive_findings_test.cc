// The archives on which libhdf5 1.10.8 crashed or hung (tests/fuzz/findings/archive/,
// fuzzed from the format-1 seed corpus/archive/small.h5), corrupted the same way in the format-2
// seed corpus/archive/small_v2.h5, give a clean InputError or the unchanged map; never a crash, a
// hang or a different map. "The same way", twice: (1) the reproducer's changed bytes written at the
// same file offsets; (2) the changes that fell into an object header of the format-1 file written
// at the same position in that object's header in the format-2 file (the structure the crash came
// from; format 2 has no global heap, the other crashing structure). Each case runs in a child
// process, so a crash or hang is reported as a failure naming the reproducer.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <map>

#include "formats/whole_map.h"
#include "steadymap/formats/io/archive_check.h"
#include "steadymap/formats/core/error.h"
#include "test_util.h"

namespace steadymap {
namespace {

namespace fs = std::filesystem;

const fs::path kFuzz = fs::path(STEADYMAP_SOURCE_DIR) / "tests" / "fuzz";

struct Header {
  std::uint64_t address = 0, size = 0;
};

herr_t collect_header(hid_t, const char* name, const H5O_info_t* info, void* data) {
  (*static_cast<std::map<std::string, Header>*>(data))[name] = {info->addr, info->hdr.space.total};
  return 0;
}

/// Object path -> where its (first) object header chunk lies in the file.
std::map<std::string, Header> object_headers(const std::string& path) {
  std::map<std::string, Header> out;
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(f, 0) << path;
  H5Ovisit2(f, H5_INDEX_NAME, H5_ITER_INC, collect_header, &out, H5O_INFO_BASIC | H5O_INFO_HDR);
  H5Fclose(f);
  return out;
}

/// The reproducer's bytes at the offsets where it differs from the seed, written into `target`.
std::vector<char> same_offsets(const std::vector<char>& seed, const std::vector<char>& bad, std::vector<char> target) {
  for (std::size_t i = 0; i < std::min({seed.size(), bad.size(), target.size()}); ++i) {
    if (seed[i] != bad[i]) target[i] = bad[i];
  }
  return target;
}

/// The reproducer's changes inside each object header of the seed, moved to that object's header in `target`.
std::vector<char> same_headers(const std::vector<char>& seed, const std::vector<char>& bad, std::vector<char> target,
                               const std::map<std::string, Header>& seed_headers,
                               const std::map<std::string, Header>& target_headers, std::size_t* moved) {
  for (const auto& [object, h] : seed_headers) {
    const auto t = target_headers.find(object);
    if (t == target_headers.end()) continue;
    for (std::uint64_t k = 0; k < std::min(h.size, t->second.size); ++k) {
      const std::uint64_t from = h.address + k, to = t->second.address + k;
      if (from < seed.size() && from < bad.size() && to < target.size() && seed[from] != bad[from]) target[to] = bad[from], ++*moved;
    }
  }
  return target;
}

/// 0: a clean InputError or the unchanged map; 3: a different map without an error; 4: another exception.
int read_in_child_process(const std::string& path, const testing::WholeMap& original) {
  try {
    const testing::WholeMap m = testing::read_whole_map(path);
    (void)walk_archive(path);
    return testing::map_difference(m, original).empty() ? 0 : 3;
  } catch (const InputError&) {
    return 0;
  } catch (...) {
    return 4;
  }
}

/// Exit status of the child, or 128 + signal; a child alive after 20 s is killed (SIGALRM).
int outcome(const std::string& path, const testing::WholeMap& original) {
  const pid_t pid = fork();
  if (pid == 0) {
    alarm(20);
    _exit(read_in_child_process(path, original));
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::vector<fs::path> reproducers() {
  std::vector<fs::path> out;
  for (const fs::path& dir : {kFuzz / "findings/archive/libhdf5", kFuzz / "findings/archive", kFuzz / "corpus/archive"}) {
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      if (e.is_regular_file() && name.rfind("small", 0) != 0) out.push_back(e.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ArchiveFindings, ReproducersCorruptedTheSameWayInFormat2AreCleanErrors) {
  const fs::path dir = test::scratch_dir("archive_findings");
  const std::string v1 = (kFuzz / "corpus/archive/small.h5").string(), v2 = (kFuzz / "corpus/archive/small_v2.h5").string();
  const auto seed = test::read_bytes(v1), target = test::read_bytes(v2);
  const testing::WholeMap original = testing::read_whole_map(v2);
  const auto seed_headers = object_headers(v1), target_headers = object_headers(v2);
  for (const auto& [object, h] : seed_headers) ASSERT_TRUE(target_headers.count(object)) << object;  // v2 adds /index/digest
  const auto cases = reproducers();
  ASSERT_GE(cases.size(), 7u);  // 3 libhdf5 crashes/hangs, 2 more findings, 2 of ours (fixed)
  for (const fs::path& r : cases) {
    const auto bad = test::read_bytes(r);
    std::size_t moved = 0;
    const std::pair<const char*, std::vector<char>> variants[] = {
        {"same offsets", same_offsets(seed, bad, target)},
        {"same object headers", same_headers(seed, bad, target, seed_headers, target_headers, &moved)}};
    for (const auto& [how, bytes] : variants) {
      const fs::path path = dir / (r.filename().string() + ".v2.h5");
      test::write_bytes(path, bytes);
      EXPECT_EQ(outcome(path.string(), original), 0) << r.filename() << " corrupted at the " << how
                                                     << " (0 clean, 3 a different map, 4 another exception, > 128 a signal)";
    }
    std::cout << r.filename().string() << ": " << moved << " bytes of object headers moved\n";
  }
}

}  // namespace
}  // namespace steadymap
