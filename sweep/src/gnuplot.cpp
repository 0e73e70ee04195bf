// run_gnuplot (gnuplot.hpp).
#include "coulomb2d/sweep/gnuplot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>
#include <vector>

extern char** environ;

namespace coulomb2d::sweep {

bool run_gnuplot(const std::filesystem::path& folder, const std::string& script, std::string& why) {
  const std::filesystem::path log = std::filesystem::path(script).stem().string() + ".gnuplot.log";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, folder.c_str());
  posix_spawn_file_actions_addopen(&actions, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  std::string prog = "gnuplot", arg = script;
  std::vector<char*> argv{prog.data(), arg.data(), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    why = std::string("cannot start gnuplot: ") + std::strerror(rc);
    return false;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::error_code ec;
  const std::filesystem::path log_path = folder / log;
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (!ok) {
    why = "gnuplot failed on " + (folder / script).string() + " (see " + log_path.string() + ")";
    return false;
  }
  if (std::filesystem::file_size(log_path, ec) == 0) std::filesystem::remove(log_path, ec);
  return true;
}

} // namespace coulomb2d::sweep
