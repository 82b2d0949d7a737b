#pragma once
// Child processes of the experiment: fork + exec with an argv vector (no shell, so no quoting), and
// the path of this process's own executable (to re-run steadymap per job, to find the plot script).
#include <cstddef>
#include <string>
#include <vector>

namespace steadymap {

/// Runs `exe` with `args` (argv[1..]) and waits for it. Its stdout and stderr are appended to
/// `log_path`; when `stdout_path` is given, stdout goes there instead (truncated). Returns the exit
/// status, 128 + signal when killed, 127 when `exe` could not be executed.
/// Throws InputError when no process can be forked.
int spawn_and_wait(const std::string& exe, const std::vector<std::string>& args, const std::string& log_path,
                   const std::string& stdout_path = "");

/// Runs `exe` with `args` (stdin from /dev/null) and waits for it; its stdout and stderr together go
/// to `output`, at most `limit` bytes of them. Returns the exit status as spawn_and_wait does.
/// Throws InputError when no process can be forked.
int spawn_and_capture(const std::string& exe, const std::vector<std::string>& args, std::string* output,
                      std::size_t limit = 64 * 1024);

/// The absolute path of the running executable (/proc/self/exe). Throws InputError when unreadable.
std::string self_executable();

}  // namespace steadymap
