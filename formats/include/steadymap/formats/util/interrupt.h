#pragma once
// The one signal mechanism: SIGINT and SIGTERM remove the temporary files this process is
// writing and exit 130 / 143 (128 + the signal), so an interrupted build, checkpoint, export or
// experiment leaves no "<dest>.tmp-<pid>-<n>" behind. temporary_path_for (atomic_file.h) registers each
// temporary, and whoever renames or removes it forgets it; every writer of the project (the atomic
// writer, the archive writer, the checkpoint writer, the point spool) goes through it.
#include <string>

namespace steadymap {

/// Installs the SIGINT / SIGTERM handler (call once, first thing in main). The handler is
/// async-signal-safe: it unlinks the registered paths and calls _exit(128 + signal).
void install_interrupt_cleanup();

/// Registers `path` for removal on SIGINT / SIGTERM (a fixed table of 256 paths; beyond that, or for a
/// path longer than 4095 bytes, nothing is registered and the path is only cleaned by its writer).
void register_temporary(const std::string& path);

/// Forgets `path` (after it was renamed into place or removed).
void forget_temporary(const std::string& path);

}  // namespace steadymap
