#pragma once
// Who wrote a staging folder, in enough detail to prove later that the process is dead: its PID,
// its start time (so that a reused PID is not taken for it), the boot and the PID namespace.
#include <optional>
#include <string>
#include <sys/types.h>

namespace coulomb2d::outputs::detail {

struct ProcessIdentity {
  long long pid = 0;
  unsigned long long start_time = 0; ///< /proc/PID/stat field 22 (clock ticks since boot)
  std::string boot_id;               ///< /proc/sys/kernel/random/boot_id
  std::string pid_namespace;         ///< readlink /proc/self/ns/pid, e.g. "pid:[4026531836]"
};

/// This process.
ProcessIdentity self_identity();
/// The text form written into a staging folder ("pid N\nstart T\nboot B\nns S\n"), and back
/// (nullopt when malformed).
std::string to_text(const ProcessIdentity&);
std::optional<ProcessIdentity> parse_identity(const std::string&);
/// The start time of a live process (nullopt when no such process exists here).
std::optional<unsigned long long> start_time_of(long long pid);

/// True only when the process `who` is provably not running: same boot and PID namespace as
/// ours, and its PID gone or taken by a process that started at another time; or another boot.
bool provably_dead(const ProcessIdentity& who);

} // namespace coulomb2d::outputs::detail
