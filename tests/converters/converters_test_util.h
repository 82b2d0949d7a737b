#pragma once
// Helpers for the converters tests: the real sample, error-message assertions, tiny traversals.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "steadymap/formats/core/error.h"
#include "test_util.h"

namespace steadymap::test {

/// The real Oxford Radar RobotCar sample (65 Velodyne scans, gps.csv, radar_odometry.csv).
inline std::string robotcar_sample() {
  return shared_data("oxford_radar_robotcar_2019-01-10-14-36-48-partial").string();
}

/// Success when `f` throws an InputError whose message contains every one of `parts`.
template <typename F>
::testing::AssertionResult throws_input_error(F&& f, std::initializer_list<std::string> parts) {
  try {
    f();
  } catch (const InputError& e) {
    const std::string what = e.what();
    for (const std::string& part : parts) {
      if (what.find(part) == std::string::npos) {
        return ::testing::AssertionFailure() << "message '" << what << "' lacks '" << part << "'";
      }
    }
    return ::testing::AssertionSuccess();
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "threw a non-InputError: " << e.what();
  }
  return ::testing::AssertionFailure() << "did not throw";
}

#define EXPECT_INPUT_ERROR(statement, ...) \
  EXPECT_TRUE(::steadymap::test::throws_input_error([&] { statement; }, {__VA_ARGS__}))

/// A fixture with a scratch folder of its own per test, and small text files written into it.
class ScratchFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = scratch_dir(std::string("converters_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  std::string file(const std::string& name, const std::string& text) {
    write_text(dir_ / name, text);
    return (dir_ / name).string();
  }
  std::filesystem::path dir_;
};

}  // namespace steadymap::test
