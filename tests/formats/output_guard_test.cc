// The output guard, writes through special files, and the config-file reader: known answers on
// files made here (hard links, symlinks, folders, FIFOs, /dev/null).
#include "steadymap/formats/util/output_guard.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "steadymap/formats/util/atomic_file.h"
#include "steadymap/formats/config/config_file.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/formats/util/exclusive_lock.h"
#include "test_util.h"

namespace steadymap {
namespace {

namespace fs = std::filesystem;

void write_file(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

std::string refusal(const std::string& output, const CommandInputs& inputs) {
  try {
    refuse_output_over_inputs(output, "-o", inputs);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(OutputGuard, RefusesTheInputItselfThroughHardLinksAndSymlinks) {
  const fs::path dir = test::scratch_dir("output_guard_same");
  write_file(dir / "map.h5", "map");
  fs::create_hard_link(dir / "map.h5", dir / "hard.h5");
  fs::create_symlink(dir / "map.h5", dir / "soft.h5");
  write_file(dir / "other.h5", "other");
  const CommandInputs inputs{{(dir / "map.h5").string()}, {}};
  for (const char* out : {"map.h5", "hard.h5", "soft.h5"}) {
    const std::string why = refusal((dir / out).string(), inputs);
    EXPECT_NE(why.find("is the same file as the input"), std::string::npos) << out << ": " << why;
    EXPECT_NE(why.find((dir / "map.h5").string()), std::string::npos) << why;  // names both
    EXPECT_NE(why.find(out), std::string::npos) << why;
  }
  EXPECT_EQ(refusal((dir / "other.h5").string(), inputs), "");
  EXPECT_EQ(refusal((dir / "new.h5").string(), inputs), "");
  // An input given by its symlink protects the file behind it, and a path spelt another way too.
  EXPECT_NE(refusal((dir / "map.h5").string(), {{(dir / "soft.h5").string()}, {}}), "");
  EXPECT_NE(refusal((dir / "." / "map.h5").string(), inputs), "");
}

TEST(OutputGuard, RefusesTheInputFolderAndAnythingInsideIt) {
  const fs::path dir = test::scratch_dir("output_guard_folder");
  fs::create_directories(dir / "T" / "gps");
  write_file(dir / "T" / "gps" / "ins.csv", "ins");
  fs::create_directory_symlink(dir / "T", dir / "T_link");
  const CommandInputs inputs{{}, {(dir / "T").string()}};
  EXPECT_NE(refusal((dir / "T").string(), inputs).find("is the input folder"), std::string::npos);
  EXPECT_NE(refusal((dir / "T" / "gps" / "ins.csv").string(), inputs).find("lies inside the input folder"), std::string::npos);
  EXPECT_NE(refusal((dir / "T" / "new" / "deeper.h5").string(), inputs), "");  // not existing yet, still inside
  EXPECT_NE(refusal((dir / "T_link" / "gps" / "ins.csv").string(), inputs), "");  // reached through a symlink
  EXPECT_NE(refusal((dir / "T" / "x.h5").string(), {{}, {(dir / "T_link").string()}}), "");
  // ".." after a folder that does not exist yet, then a symlink into the input.
  EXPECT_NE(refusal((dir / "not_yet" / ".." / "T_link" / "x.h5").string(), inputs), "");
  // Beside the folder, or a folder whose name starts the same, is fine.
  EXPECT_EQ(refusal((dir / "map.h5").string(), inputs), "");
  EXPECT_EQ(refusal((dir / "T2" / "map.h5").string(), inputs), "");
}

TEST(OutputGuard, SpecialFilesPassAndAreWrittenThroughNotReplaced) {
  EXPECT_EQ(refusal("/dev/null", {{"/dev/null"}, {}}), "");
  write_text_atomically("/dev/null", [](std::ostream& out) { out << "discarded\n"; });
  struct stat s {};
  ASSERT_EQ(::stat("/dev/null", &s), 0);
  EXPECT_TRUE(S_ISCHR(s.st_mode)) << "/dev/null was replaced";
  { const ExclusiveLock lock("/dev/null", "output"); }
  EXPECT_FALSE(fs::exists("/dev/null.lock"));

  const fs::path fifo = test::scratch_dir("output_guard_fifo") / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] {
    std::ifstream in(fifo);
    std::getline(in, received);
  });
  write_text_atomically(fifo.string(), [](std::ostream& out) { out << "through the pipe\n"; });
  reader.join();
  EXPECT_EQ(received, "through the pipe");
  ASSERT_EQ(::stat(fifo.c_str(), &s), 0);
  EXPECT_TRUE(S_ISFIFO(s.st_mode));
  std::vector<fs::path> beside;
  for (const auto& e : fs::directory_iterator(fifo.parent_path())) beside.push_back(e.path());
  EXPECT_EQ(beside, std::vector<fs::path>{fifo});  // no temporary next to it
  const std::string staged = "steadymap-pipe.tmp-" + std::to_string(::getpid()) + "-";
  for (const auto& e : fs::directory_iterator(fs::temp_directory_path())) {
    EXPECT_NE(e.path().filename().string().rfind(staged, 0), 0u) << "left " << e.path();
  }
}

TEST(OutputGuard, NamesFromDataFilesStayOneComponent) {
  for (const char* good : {"2019-01-10-11-46-21-radar-oxford-10k", "00", "a..b", "day 1"}) {
    EXPECT_EQ(safe_name_component(good, "preset.json: traversals[0].name"), good);
  }
  const std::vector<std::string> bad_names{"", ".", "..", "../../../X", "/abs", "a/b", "a\\b", "a\nb", std::string(201, 'x')};
  for (const std::string& bad : bad_names) {
    try {
      safe_name_component(bad, "preset.json: traversals[0].name");
      ADD_FAILURE() << "accepted " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("preset.json: traversals[0].name"), std::string::npos) << e.what();
    }
  }
}

TEST(ConfigFile, ReadsRegularFilesOnlyAndBounded) {
  const fs::path dir = test::scratch_dir("config_file");
  write_file(dir / "c.yaml", "map:\n  voxel_size: 0.5\n");
  EXPECT_EQ(read_config_file((dir / "c.yaml").string(), "build configuration"), "map:\n  voxel_size: 0.5\n");
  auto error_of = [](const std::string& path) {
    try {
      read_config_file(path, "build configuration");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of("/dev/urandom").find("found a device"), std::string::npos);
  EXPECT_NE(error_of(dir.string()).find("found a folder"), std::string::npos);
  EXPECT_NE(error_of((dir / "missing.yaml").string()).find("cannot open the build configuration"), std::string::npos);
  const fs::path big = dir / "big.yaml";
  write_file(big, "");
  fs::resize_file(big, kMaxConfigFileBytes + 1);  // sparse: no disk used
  EXPECT_NE(error_of(big.string()).find("at most 16 MiB"), std::string::npos) << error_of(big.string());
}

}  // namespace
}  // namespace steadymap
