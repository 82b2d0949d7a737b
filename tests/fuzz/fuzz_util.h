#pragma once
// Shared by the libFuzzer harnesses: the readers take paths, so each input is written to a file in
// a per-process temporary folder (removed at exit). Only steadymap::InputError is an accepted
// outcome of a bad input; any other exception escapes and libFuzzer reports it as a crash.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "steadymap/formats/core/error.h"

namespace steadymap::fuzz {

/// The per-process scratch folder ($TMPDIR or /tmp)/steadymap_fuzz_<pid>.
inline const std::string& scratch_dir() {
  // Never destroyed, so the exit handler that removes the folder can still read it.
  static const std::string* const dir = [] {
    const char* base = std::getenv("TMPDIR");
    auto* d = new std::string(std::string(base && *base ? base : "/tmp") + "/steadymap_fuzz_" +
                              std::to_string(::getpid()));
    std::filesystem::create_directories(*d);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(scratch_dir(), ec);
    });
    return d;
  }();
  return *dir;
}

/// Writes the input to <scratch>/<relative> (creating parent folders) and returns the path.
inline std::string write_input(const std::uint8_t* data, std::size_t size, const std::string& relative) {
  const std::filesystem::path path = std::filesystem::path(scratch_dir()) / relative;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  return path.string();
}

/// Runs f; an InputError is the expected answer to a bad input, everything else propagates.
template <class F>
void accept_input_error(F&& f) {
  try {
    f();
  } catch (const InputError&) {
  }
}

}  // namespace steadymap::fuzz
