#pragma once
// The one exception type for bad files and bad user input. Programmer invariants use assert.
// Messages name the file, the record (line, byte offset or HDF5 object), what was expected and
// what was found; the CLI prints what() on one line and exits non-zero.
#include <cstddef>
#include <stdexcept>
#include <string>

namespace steadymap {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// "<file>: <where>: <what>" — the shape of every InputError message.
std::string located(const std::string& file, const std::string& where, const std::string& what);

/// The system's reason for the last failed call, strerror(errno), or `fallback` when errno is 0.
/// Libraries (HDF5, libpng, octomap) report a failed write without a reason; set errno = 0 before
/// the call and this names it ("No space left on device", "Read-only file system", ...).
std::string system_reason(const std::string& fallback);

/// Input quoted in a message, bounded and printable: the text between single quotes, cut
/// after `limit` bytes with the full length stated ("... (5000000 bytes)"), every byte that is not
/// printable ASCII (control bytes, bytes >= 0x7f) as \xNN, and a leading UTF-8 byte order mark named
/// ("a UTF-8 byte order mark, then '...'"). Every reader that echoes a line or a token uses it.
std::string quote_input(const std::string& text, std::size_t limit = 120);

}  // namespace steadymap
