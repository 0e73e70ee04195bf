#pragma once
// Running a helper program (gnuplot) without a shell: the arguments are passed to the program as
// they are, so no byte of a path or a title is ever interpreted by /bin/sh.
#include <filesystem>
#include <string>
#include <vector>

namespace coulomb2d::outputs {

struct ProgramResult {
  bool started = false; ///< false: the program could not be started (`error` says why)
  int exit_status = -1; ///< the exit status when it exited normally, else -1
  int signal = 0;       ///< the signal that ended it, else 0
  std::string error;    ///< why it did not start, or how it ended when not with status 0
  bool ok() const { return started && exit_status == 0; }
};

/// Runs argv[0] (looked up in PATH) with the arguments argv[1..], in the working folder `cwd`,
/// stdin from /dev/null, stdout and stderr written to `log` (created or truncated), and waits for
/// it. posix_spawnp with an argument vector: no shell.
ProgramResult run_program(const std::vector<std::string>& argv, const std::filesystem::path& cwd,
                          const std::filesystem::path& log);

} // namespace coulomb2d::outputs
