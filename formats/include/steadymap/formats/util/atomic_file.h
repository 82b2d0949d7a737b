#pragma once
// Crash-safe output: write to a temporary file in the destination folder, then rename into place.
// A killed writer leaves at most a "<dest>.tmp-<pid>-<n>" file, never a partial file at <dest>.
// A destination that is a device or a FIFO (`-o /dev/null`) is written through, never replaced.
#include <functional>
#include <string>

namespace steadymap {

/// True when `path` exists and is neither a regular file nor a folder (a device such as /dev/null, a
/// FIFO, a socket): writers write through such a destination instead of replacing it.
bool is_special_file(const std::string& path);

/// Path of a fresh temporary file next to `destination` (same folder, so rename is atomic), registered
/// for removal on SIGINT / SIGTERM (interrupt.h); forget_temporary it once renamed or removed.
std::string temporary_path_for(const std::string& destination);

/// Calls write(tmp_path), fsyncs and renames tmp_path to destination; a special destination (a
/// device, a FIFO) gets the bytes copied into it instead and stays what it is. On any exception the
/// temporary file is removed and the exception propagates. Errors name the destination.
void write_atomically(const std::string& destination,
                      const std::function<void(const std::string& tmp_path)>& write);

/// Same, for text written through a std::ostream.
void write_text_atomically(const std::string& destination,
                           const std::function<void(std::ostream& out)>& write);

}  // namespace steadymap
