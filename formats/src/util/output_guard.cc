#include "steadymap/formats/util/output_guard.h"

#include <sys/stat.h>

#include <filesystem>
#include <system_error>
#include <vector>

#include "steadymap/formats/core/error.h"

namespace steadymap {
namespace {

namespace fs = std::filesystem;

/// The ways `path` can be read: with every symlink of its existing part resolved, and with its ".."
/// taken textually first (weakly_canonical treats a ".." after a part that does not exist yet by
/// text, so "new/../L/x", L a symlink, must be resolved both ways). A part that cannot be resolved
/// (a loop, no permission) leaves the textual form.
std::vector<fs::path> resolved(const std::string& path) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(path, ec);
  if (ec) return {};
  std::vector<fs::path> forms;
  for (const fs::path& p : {absolute, absolute.lexically_normal()}) {
    const fs::path canonical = fs::weakly_canonical(p, ec);
    forms.push_back(ec ? p.lexically_normal() : canonical);
  }
  return forms;
}

bool is_within(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
    if (o->empty() && std::next(o) == outer.end()) break;  // a trailing separator
    if (i == inner.end() || *i != *o) return false;
  }
  return true;
}

bool any_pair(const std::vector<fs::path>& a, const std::vector<fs::path>& b, bool (*relation)(const fs::path&, const fs::path&)) {
  for (const fs::path& x : a) {
    for (const fs::path& y : b) {
      if (relation(x, y)) return true;
    }
  }
  return false;
}

bool same_path(const fs::path& a, const fs::path& b) { return a == b; }

[[noreturn]] void refuse(const std::string& option, const std::string& output, const std::string& why,
                         const std::string& input, const std::string& advice) {
  throw InputError(option + " " + quote_input(output, 240) + ": " + why + " " + quote_input(input, 240) + "; " + advice);
}

}  // namespace

void refuse_output_over_inputs(const std::string& output, const std::string& option, const CommandInputs& inputs,
                               const std::string& inputs_are) {
  struct stat out_stat {};
  const bool out_exists = ::stat(output.c_str(), &out_stat) == 0;
  if (out_exists && !S_ISREG(out_stat.st_mode) && !S_ISDIR(out_stat.st_mode)) return;  // a device, a FIFO
  const std::vector<fs::path> out_paths = resolved(output);
  const std::string advice = inputs_are == "input" ? "choose an output path outside what the command reads"
                                                   : "give each output its own path";
  auto same_inode = [&](const std::string& input) {
    struct stat in_stat {};
    return out_exists && ::stat(input.c_str(), &in_stat) == 0 && in_stat.st_dev == out_stat.st_dev &&
           in_stat.st_ino == out_stat.st_ino;
  };
  for (const std::string& file : inputs.files) {
    if (same_inode(file) || any_pair(out_paths, resolved(file), same_path)) {
      refuse(option, output, "is the same file as the " + inputs_are, file, advice);
    }
  }
  for (const std::string& folder : inputs.folders) {
    if (same_inode(folder)) refuse(option, output, "is the " + inputs_are + " folder", folder, advice);
    if (any_pair(out_paths, resolved(folder), is_within)) {
      refuse(option, output, "lies inside the " + inputs_are + " folder", folder, advice);
    }
  }
}

const std::string& safe_name_component(const std::string& name, const std::string& where) {
  auto refuse_name = [&](const std::string& why) {
    throw InputError(where + ": the name " + quote_input(name) + " " + why +
                     "; names are used as one file or folder name inside the output folder");
  };
  if (name.empty()) refuse_name("is empty");
  if (name == "." || name == "..") refuse_name("is a relative folder reference");
  if (name.size() > 200) refuse_name("is longer than 200 bytes");
  for (const char c : name) {
    if (c == '/' || c == '\\') refuse_name("holds a path separator");
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) refuse_name("holds a control byte");
  }
  return name;
}

}  // namespace steadymap
