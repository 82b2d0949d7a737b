#pragma once
// The one reader of configuration files (YAML configs, preset.json, index files): a regular file of
// at most kMaxConfigFileBytes, read whole. A device (`--config /dev/urandom`), a FIFO or a folder is
// refused before anything is read, so a config can neither block nor grow without bound.
#include <cstddef>
#include <string>

namespace steadymap {

/// Configuration files larger than this are refused [B] (the project's own are a few kB).
inline constexpr std::size_t kMaxConfigFileBytes = std::size_t{16} << 20;

/// The text of `path`. InputError naming the file and `what` ("build configuration") when it does
/// not exist, is not a regular file, is larger than kMaxConfigFileBytes or cannot be read.
std::string read_config_file(const std::string& path, const std::string& what);

}  // namespace steadymap
