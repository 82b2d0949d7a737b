#include "steadymap/formats/output_guard.h"

#include <sys/stat.h>

#include <filesystem>
#include <system_error>

#include "steadymap/formats/error.h"

namespace steadymap {
namespace {

namespace fs = std::filesystem;

/// The path with every symlink of its existing part resolved ("" when that fails).
fs::path resolved(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  return ec ? fs::path() : p;
}

bool is_within(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
    if (o->empty() && std::next(o) == outer.end()) break;  // a trailing separator
    if (i == inner.end() || *i != *o) return false;
  }
  return true;
}

[[noreturn]] void refuse(const std::string& option, const std::string& output, const std::string& why,
                         const std::string& input) {
  throw InputError(option + " " + quote_input(output, 240) + ": " + why + " " + quote_input(input, 240) +
                   "; choose an output path outside what the command reads");
}

}  // namespace

void refuse_output_over_inputs(const std::string& output, const std::string& option, const CommandInputs& inputs) {
  struct stat out_stat {};
  const bool out_exists = ::stat(output.c_str(), &out_stat) == 0;
  if (out_exists && !S_ISREG(out_stat.st_mode) && !S_ISDIR(out_stat.st_mode)) return;  // a device, a FIFO
  const fs::path out_path = resolved(output);
  auto same_inode = [&](const std::string& input) {
    struct stat in_stat {};
    return out_exists && ::stat(input.c_str(), &in_stat) == 0 && in_stat.st_dev == out_stat.st_dev &&
           in_stat.st_ino == out_stat.st_ino;
  };
  for (const std::string& file : inputs.files) {
    if (same_inode(file) || (!out_path.empty() && out_path == resolved(file))) {
      refuse(option, output, "is the same file as the input", file);
    }
  }
  for (const std::string& folder : inputs.folders) {
    if (same_inode(folder)) refuse(option, output, "is the input folder", folder);
    const fs::path folder_path = resolved(folder);
    if (!out_path.empty() && !folder_path.empty() && is_within(out_path, folder_path)) {
      refuse(option, output, "lies inside the input folder", folder);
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
