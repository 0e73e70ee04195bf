#pragma once
// Removal of staging folders when the process is interrupted (SIGINT, SIGTERM, SIGHUP): the
// handler removes every registered folder with async-signal-safe calls only, then lets the signal
// end the process as it would have (the exit status still says which signal).
#include <string>

namespace coulomb2d::outputs::detail {

/// Registers `path` for removal on SIGINT, SIGTERM and SIGHUP (installing the handlers on first
/// use; a signal that is ignored, e.g. SIGHUP under nohup, stays ignored). Returns the slot, or -1
/// when all slots are taken or the path is too long (then only the destructor cleans up).
int register_cleanup(const std::string& path);
/// Changes the path of a slot (e.g. to the old output after a swap). No-op for slot -1.
void update_cleanup(int slot, const std::string& path);
/// Releases a slot. No-op for slot -1.
void unregister_cleanup(int slot);

/// Removes `path` and everything under it (symbolic links are removed, never followed) using
/// only open/openat, getdents64, fstatat, unlinkat and close. True when nothing is left.
bool remove_tree_signal_safe(const char* path) noexcept;

} // namespace coulomb2d::outputs::detail
