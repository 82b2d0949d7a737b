#include "steadymap/experiment/fingerprint.h"

#include <sys/stat.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "steadymap/formats/atomic_file.h"
#include "steadymap/formats/version.h"

namespace steadymap {
namespace fs = std::filesystem;

namespace {

// Options whose value is an output of the job, not an input.
bool is_output_option(const std::string& a) { return a == "-o" || a == "--output" || a == "--out" || a == "--log"; }

// 64-bit FNV-1a, to fold a folder's many (path, size, mtime) triples into one digest.
void fnv(std::uint64_t* h, const std::string& s) {
  for (unsigned char c : s) *h = (*h ^ c) * 1099511628211ull;
  *h = (*h ^ 0xffu) * 1099511628211ull;  // separator
}

std::string file_identity(const fs::path& p) {
  struct stat st {};
  if (::stat(p.c_str(), &st) != 0) return "missing";
  return std::to_string(static_cast<long long>(st.st_size)) + ":" + std::to_string(static_cast<long long>(st.st_mtim.tv_sec)) + "." +
         std::to_string(static_cast<long long>(st.st_mtim.tv_nsec));
}

// A file: its size and mtime. A folder: a digest of every regular file under it (sorted relative paths).
nlohmann::json input_identity(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    std::vector<std::string> files;
    for (auto it = fs::recursive_directory_iterator(path, fs::directory_options::skip_permission_denied, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
      if (it->is_regular_file(ec)) files.push_back(it->path().lexically_relative(path).string());
    }
    std::sort(files.begin(), files.end());
    std::uint64_t h = 1469598103934665603ull;
    for (const std::string& f : files) {
      fnv(&h, f);
      fnv(&h, file_identity(fs::path(path) / f));
    }
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
    return {{"path", path}, {"files", files.size()}, {"digest", hex}};
  }
  return {{"path", path}, {"identity", file_identity(path)}};
}

}  // namespace

std::string job_fingerprint(const ExperimentJob& job) {
  nlohmann::json inputs = nlohmann::json::array();
  std::vector<std::string> seen;
  auto add = [&](const std::string& path) {
    if (path.empty() || std::find(seen.begin(), seen.end(), path) != seen.end()) return;
    seen.push_back(path);
    inputs.push_back(input_identity(path));
  };
  for (std::size_t i = 0; i < job.argv.size(); ++i) {
    if (is_output_option(job.argv[i])) {
      ++i;  // skip the output's value
      continue;
    }
    std::error_code ec;
    if (job.argv[i].find('/') != std::string::npos && fs::exists(job.argv[i], ec)) add(job.argv[i]);
  }
  add(job.reference);
  add(job.reference_gt);  // the aligned ground truth behind ate_gt
  add(job.poses);         // a KITTI/PCD traversal's TUM poses and odometry (dataset_index.h)
  add(job.odometry);
  nlohmann::json j = {{"id", job.id}, {"version", writer_version_string()}, {"command", job.argv}, {"inputs", inputs}};
  // The source of the job's traversal. A RobotCar traversal without poses or odometry files (every
  // data set of `simulate`) keeps the fingerprint it had before sources, so its results are reused.
  if ((!job.source_format.empty() && job.source_format != "robotcar") || !job.poses.empty() || !job.odometry.empty())
    j["source"] = {{"format", job.source_format}, {"poses", job.poses}, {"odometry", job.odometry}};
  return j.dump();
}

std::string fingerprint_path(const ExperimentJob& job) { return job.output + ".fingerprint.json"; }

std::string stored_fingerprint(const ExperimentJob& job) {
  std::ifstream in(fingerprint_path(job), std::ios::binary);
  if (!in) return "";
  std::ostringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

void store_fingerprint(const ExperimentJob& job, const std::string& fingerprint) {
  write_text_atomically(fingerprint_path(job), [&](std::ostream& o) { o << fingerprint << "\n"; });
}

}  // namespace steadymap
