#include "steadymap/experiment/fingerprint.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "steadymap/formats/util/atomic_file.h"
#include "steadymap/formats/io/digest.h"
#include "steadymap/formats/core/version.h"

namespace steadymap {
namespace fs = std::filesystem;

namespace {

// Options whose value is an output of the job, not an input.
bool is_output_option(const std::string& a) { return a == "-o" || a == "--output" || a == "--out" || a == "--log"; }

std::string hex16(std::uint64_t v) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(v));
  return hex;
}

/// Continues an FNV-1a 64 hash over `s` and a separator byte (so "ab","c" and "a","bc" differ).
void fold(std::uint64_t* h, const std::string& s) {
  *h = fnv1a64(s.data(), s.size(), *h);
  const unsigned char separator = 0xff;
  *h = fnv1a64(&separator, 1, *h);
}

std::int64_t nanoseconds(const struct timespec& t) { return static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec; }

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
}

/// What the cache keys a regular file's digest by: a change of any of them means the bytes may differ.
struct FileKey {
  std::int64_t size = 0, mtime_ns = 0, ctime_ns = 0;
  std::uint64_t inode = 0;
  bool operator==(const FileKey& o) const {
    return size == o.size && mtime_ns == o.mtime_ns && ctime_ns == o.ctime_ns && inode == o.inode;
  }
};

enum class FileKind { kMissing, kRegular, kSpecial };

FileKind stat_file(const fs::path& p, FileKey* key) {
  struct stat st {};
  if (::stat(p.c_str(), &st) != 0) return FileKind::kMissing;
  if (!S_ISREG(st.st_mode)) return FileKind::kSpecial;
  *key = {static_cast<std::int64_t>(st.st_size), nanoseconds(st.st_mtim), nanoseconds(st.st_ctim), static_cast<std::uint64_t>(st.st_ino)};
  return FileKind::kRegular;
}

/// FNV-1a 64 over the file's bytes, or nothing when it cannot be read whole.
std::optional<std::uint64_t> content_digest(const fs::path& p) {
  const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  std::vector<unsigned char> buffer(1 << 20);
  std::uint64_t h = kFnv1a64Offset;
  ssize_t n = 0;
  while ((n = ::read(fd, buffer.data(), buffer.size())) > 0) h = fnv1a64(buffer.data(), static_cast<std::size_t>(n), h);
  ::close(fd);
  if (n < 0) return std::nullopt;
  return h;
}

struct CachedDigest {
  FileKey key;
  std::uint64_t digest = 0;
  bool keep = false;  ///< Old enough to vouch for in the cache folder (kRacyWindowNs).
};

/// One input's digests by path relative to it.
using DigestTable = std::map<std::string, CachedDigest>;

constexpr const char* kCacheHeader = "# steadymap input digests 1\t";

template <typename T>
bool parse_number(const std::string& s, T* v, int base = 10) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), *v, base);
  return !s.empty() && ec == std::errc() && end == s.data() + s.size();
}

/// One cache line: digest, size, mtime, ctime, inode, relative path; false when it is not one.
bool parse_cache_line(const std::string& line, std::string* rel, CachedDigest* d) {
  std::vector<std::string> f;
  std::stringstream s(line);
  for (std::string field; std::getline(s, field, '\t');) f.push_back(field);
  if (f.size() != 6 || f[0].size() != 16 || f[5].empty()) return false;
  if (!parse_number(f[0], &d->digest, 16) || !parse_number(f[1], &d->key.size) || !parse_number(f[2], &d->key.mtime_ns) ||
      !parse_number(f[3], &d->key.ctime_ns) || !parse_number(f[4], &d->key.inode))
    return false;
  d->keep = true;
  *rel = f[5];
  return true;
}

DigestTable read_cache(const std::string& file, const std::string& root) {
  DigestTable table;
  std::ifstream in(file, std::ios::binary);
  std::string line;
  if (!in || !std::getline(in, line) || line != kCacheHeader + root) return table;  // none, or another input's
  while (std::getline(in, line)) {
    std::string rel;
    CachedDigest d;
    if (parse_cache_line(line, &rel, &d)) table[rel] = d;
  }
  return table;
}

void write_cache(const std::string& file, const std::string& root, const DigestTable& table) {
  fs::create_directories(fs::path(file).parent_path());
  write_text_atomically(file, [&](std::ostream& o) {
    o << kCacheHeader << root << "\n";
    for (const auto& [rel, d] : table) {
      if (!d.keep || rel.find_first_of("\t\n\r") != std::string::npos) continue;
      o << hex16(d.digest) << "\t" << d.key.size << "\t" << d.key.mtime_ns << "\t" << d.key.ctime_ns << "\t" << d.key.inode << "\t" << rel
        << "\n";
    }
  });
}

/// The digests this process knows, per cache file, loaded once each; an input is fingerprinted under
/// its cache file's lock, so the runner's threads never hash one file twice at once.
class DigestCaches {
 public:
  struct Entry {
    std::mutex mutex;
    bool loaded = false;
    DigestTable table;
  };

  static DigestCaches& process() {
    static DigestCaches caches;
    return caches;
  }

  Entry& entry(const std::string& cache_file) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::unique_ptr<Entry>& e = entries_[cache_file];
    if (!e) e = std::make_unique<Entry>();
    return *e;
  }

 private:
  std::mutex mutex_;
  std::map<std::string, std::unique_ptr<Entry>> entries_;
};

/// The identity of one file of an input: its digest as 16 hex digits, or what it is when it has none.
std::string file_identity(const fs::path& path, const std::string& rel, DigestTable* table, bool* changed) {
  FileKey key;
  const FileKind kind = stat_file(path, &key);
  if (kind == FileKind::kMissing) return "missing";
  if (kind == FileKind::kSpecial) return "special file";
  const auto cached = table->find(rel);
  if (cached != table->end() && cached->second.key == key) return hex16(cached->second.digest);
  const std::int64_t hashed_at = now_ns();
  const std::optional<std::uint64_t> digest = content_digest(path);
  if (!digest) return "unreadable";
  FileKey after;
  const bool steady = stat_file(path, &after) == FileKind::kRegular && after == key;  // not written to while it was read
  if (steady) {
    (*table)[rel] = {key, *digest, key.ctime_ns + kRacyWindowNs <= hashed_at};
    *changed = true;
  }
  return hex16(*digest);
}

/// A file: its digest. A folder: a digest of every regular file under it (sorted relative paths) with
/// its digest. `table` holds the input's cached digests and gets those it lacked; entries of files
/// that are gone are dropped.
nlohmann::json identity_with(const std::string& path, DigestTable* table, bool* changed) {
  std::error_code ec;
  if (!fs::is_directory(path, ec)) return {{"path", path}, {"digest", file_identity(path, ".", table, changed)}};
  // Symlinked folders are followed (data sets often link velodyne_left/ to another disk); a link
  // back to a folder already being walked is not entered again.
  std::vector<std::string> files;
  std::set<fs::path> walking;
  const auto options = fs::directory_options::skip_permission_denied | fs::directory_options::follow_directory_symlink;
  for (auto it = fs::recursive_directory_iterator(path, options, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (it->is_directory(ec)) {
      const fs::path real = fs::canonical(it->path(), ec);
      if (ec || !walking.insert(real).second || fs::equivalent(real, path, ec)) it.disable_recursion_pending();
      ec.clear();
      continue;
    }
    if (it->is_regular_file(ec)) files.push_back(it->path().lexically_relative(path).string());
  }
  std::sort(files.begin(), files.end());
  std::uint64_t h = kFnv1a64Offset;
  for (const std::string& f : files) {
    fold(&h, f);
    fold(&h, file_identity(fs::path(path) / f, f, table, changed));
  }
  for (auto it = table->begin(); it != table->end();) {
    if (std::binary_search(files.begin(), files.end(), it->first)) {
      ++it;
    } else {
      it = table->erase(it);
      *changed = true;
    }
  }
  return {{"path", path}, {"files", files.size()}, {"digest", hex16(h)}};
}

/// The identity of an input, its file digests taken from and kept in the cache of `plan_dir` (none
/// when it is empty: every file is hashed).
nlohmann::json input_identity(const std::string& path, const std::string& plan_dir) {
  bool changed = false;
  if (plan_dir.empty()) {
    DigestTable scratch;
    return identity_with(path, &scratch, &changed);
  }
  const std::string cache_file = input_digest_cache_path(plan_dir, path);
  const std::string root = fs::absolute(path).lexically_normal().string();
  DigestCaches::Entry& cache = DigestCaches::process().entry(cache_file);
  std::lock_guard<std::mutex> lock(cache.mutex);
  if (!cache.loaded) cache.table = read_cache(cache_file, root), cache.loaded = true;
  nlohmann::json identity = identity_with(path, &cache.table, &changed);
  if (changed) write_cache(cache_file, root, cache.table);
  return identity;
}

}  // namespace

std::string input_digest_cache_path(const std::string& plan_dir, const std::string& input) {
  const std::string root = fs::absolute(input).lexically_normal().string();
  return (fs::path(plan_dir) / "input_digests" / (hex16(fnv1a64(root.data(), root.size())) + ".tsv")).string();
}

std::string job_fingerprint(const ExperimentJob& job) {
  nlohmann::json inputs = nlohmann::json::array();
  std::vector<std::string> seen;
  auto add = [&](const std::string& path) {
    if (path.empty() || std::find(seen.begin(), seen.end(), path) != seen.end()) return;
    seen.push_back(path);
    inputs.push_back(input_identity(path, job.plan_dir));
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
  // data set of `simulate`) has none.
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
