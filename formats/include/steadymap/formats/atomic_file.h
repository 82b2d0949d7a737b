#pragma once
// Crash-safe output: write to a temporary file in the destination folder, then rename into place.
// A killed writer leaves at most a "<dest>.tmp-<pid>-<n>" file, never a partial file at <dest>.
#include <functional>
#include <string>

namespace steadymap {

/// Path of a fresh temporary file next to `destination` (same folder, so rename is atomic), registered
/// for removal on SIGINT / SIGTERM (interrupt.h); forget_temporary it once renamed or removed.
std::string temporary_path_for(const std::string& destination);

/// Calls write(tmp_path), fsyncs and renames tmp_path to destination. On any exception the
/// temporary file is removed and the exception propagates. Errors name the destination.
void write_atomically(const std::string& destination,
                      const std::function<void(const std::string& tmp_path)>& write);

/// Same, for text written through a std::ostream.
void write_text_atomically(const std::string& destination,
                           const std::function<void(std::ostream& out)>& write);

}  // namespace steadymap
