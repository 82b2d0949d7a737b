#pragma once
// Small helpers shared by the test suites.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace steadymap::test {

/// A fresh, empty folder under the build tree for one test. The running test's name is appended, so
/// tests of one fixture that ctest runs in parallel processes never share a folder.
inline std::filesystem::path scratch_dir(const std::string& name) {
  std::string unique = name;
  if (const auto* info = ::testing::UnitTest::GetInstance()->current_test_info()) {
    unique += std::string(".") + info->test_suite_name() + "." + info->name();
  }
  const std::filesystem::path dir = std::filesystem::path(STEADYMAP_BINARY_DIR) / "test_scratch" / unique;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::vector<char> read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), {});
}

inline void write_bytes(const std::filesystem::path& path, const std::vector<char>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

/// True when no "*.tmp-*" file is left in dir.
inline bool no_temporary_files(const std::filesystem::path& dir) {
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().filename().string().find(".tmp-") != std::string::npos) return false;
  }
  return true;
}

/// Path into ../shared/data.
inline std::filesystem::path shared_data(const std::string& relative) {
  return std::filesystem::path(STEADYMAP_SHARED_DATA) / relative;
}

}  // namespace steadymap::test
