// ExclusiveLock: one writer per output, released when the holder goes, however it goes.
#include "steadymap/formats/util/exclusive_lock.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "steadymap/formats/core/error.h"
#include "test_util.h"

namespace steadymap {
namespace {

std::string output_in(const std::string& test) { return (test::scratch_dir("exclusive_lock_" + test) / "map.h5").string(); }

TEST(ExclusiveLock, SecondWriterIsRefusedNamingTheHolder) {
  const std::string out = output_in("second");
  const ExclusiveLock first(out, "output");
  try {
    const ExclusiveLock second(out, "output");
    FAIL() << "a second lock of the same output was granted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(out), std::string::npos) << what;
    EXPECT_NE(what.find("pid " + std::to_string(getpid())), std::string::npos) << what;
    EXPECT_NE(what.find("one writer per output"), std::string::npos) << what;
  }
}

TEST(ExclusiveLock, ReleasedLockLeavesNoFileAndCanBeTakenAgain) {
  const std::string out = output_in("again");
  { const ExclusiveLock lock(out, "output"); EXPECT_TRUE(std::filesystem::exists(out + ".lock")); }
  EXPECT_FALSE(std::filesystem::exists(out + ".lock"));
  const ExclusiveLock again(out, "output");
  EXPECT_TRUE(std::filesystem::exists(out + ".lock"));
}

TEST(ExclusiveLock, KilledHolderReleasesIt) {
  const std::string out = output_in("killed");
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const ExclusiveLock lock(out, "output");
    const char c = 'x';
    if (write(ready[1], &c, 1) != 1) _exit(1);
    pause();
    _exit(0);
  }
  char c = 0;
  ASSERT_EQ(read(ready[0], &c, 1), 1);
  EXPECT_THROW(ExclusiveLock(out, "output"), InputError);  // held by the child
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status));
  EXPECT_NO_THROW(ExclusiveLock(out, "output"));  // the lock file is left, the lock is gone with the child
  close(ready[0]);
  close(ready[1]);
}

TEST(ExclusiveLock, MissingFolderIsAnErrorNamingTheLockFile) {
  const std::string out = output_in("missing_parent") + ".d/sub/map.h5";
  try {
    const ExclusiveLock lock(out, "output");
    FAIL() << "locked in a folder that does not exist";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(out + ".lock"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace steadymap
