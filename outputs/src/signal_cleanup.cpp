// Staging folders removed on SIGINT, SIGTERM and SIGHUP (signal_cleanup.hpp).
#include "signal_cleanup.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstring>

namespace coulomb2d::outputs::detail {

namespace {

constexpr int max_slots = 8;
constexpr int max_depth = 32; // deeper trees are left to the destructor (ours are 2 deep)

struct Slot {
  volatile std::sig_atomic_t used = 0;
  char path[PATH_MAX] = {};
};
std::array<Slot, max_slots> slots;
constexpr std::array<int, 3> cleanup_signals{SIGINT, SIGTERM, SIGHUP};
bool installed = false;

// Removes every entry of the open folder `fd` (recursively), then nothing else. Reads the folder
// again from the start until a pass finds nothing to remove (removal while reading may skip).
bool clear_folder(int fd, int depth) noexcept {
  alignas(8) char buf[4096];
  bool removed_any = true, ok = true;
  while (removed_any) {
    removed_any = false;
    if (::lseek(fd, 0, SEEK_SET) < 0) return false;
    for (;;) {
      const ssize_t n = ::getdents64(fd, buf, sizeof buf);
      if (n <= 0) break;
      for (ssize_t off = 0; off < n;) {
        const auto* d = reinterpret_cast<const struct dirent64*>(buf + off);
        off += d->d_reclen;
        const char* name = d->d_name;
        if (std::strcmp(name, ".") == 0 || std::strcmp(name, "..") == 0) continue;
        bool is_dir = d->d_type == DT_DIR;
        if (d->d_type == DT_UNKNOWN) {
          struct stat st;
          is_dir = ::fstatat(fd, name, &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISDIR(st.st_mode);
        }
        if (is_dir) {
          if (depth >= max_depth) {
            ok = false;
            continue;
          }
          const int sub = ::openat(fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
          if (sub < 0) {
            ok = false;
            continue;
          }
          ok = clear_folder(sub, depth + 1) && ok;
          ::close(sub);
          if (::unlinkat(fd, name, AT_REMOVEDIR) == 0) removed_any = true;
        } else if (::unlinkat(fd, name, 0) == 0) {
          removed_any = true;
        } else {
          ok = false;
        }
      }
    }
  }
  return ok;
}

extern "C" void on_cleanup_signal(int sig) {
  const int saved_errno = errno;
  for (Slot& s : slots)
    if (s.used) remove_tree_signal_safe(s.path);
  errno = saved_errno;
  // SA_RESETHAND restored the default action: the re-raised signal ends the process as the
  // original one would have, once this handler returns.
  ::raise(sig);
}

void install_handlers() {
  if (installed) return;
  installed = true;
  for (int sig : cleanup_signals) {
    struct sigaction old {};
    if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    struct sigaction sa {};
    sa.sa_handler = on_cleanup_signal;
    sigfillset(&sa.sa_mask); // nothing else interrupts the cleanup
    sa.sa_flags = SA_RESETHAND;
    ::sigaction(sig, &sa, nullptr);
  }
}

// Blocks the cleanup signals while a slot is edited, so the handler never sees half a path.
class Blocked {
public:
  Blocked() {
    sigset_t set;
    sigemptyset(&set);
    for (int sig : cleanup_signals) sigaddset(&set, sig);
    ::sigprocmask(SIG_BLOCK, &set, &old_);
  }
  ~Blocked() { ::sigprocmask(SIG_SETMASK, &old_, nullptr); }
  Blocked(const Blocked&) = delete;
  Blocked& operator=(const Blocked&) = delete;

private:
  sigset_t old_;
};

} // namespace

bool remove_tree_signal_safe(const char* path) noexcept {
  struct stat st;
  if (::lstat(path, &st) != 0) return errno == ENOENT;
  if (!S_ISDIR(st.st_mode)) return ::unlink(path) == 0;
  const int fd = ::open(path, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return false;
  clear_folder(fd, 0);
  ::close(fd);
  return ::rmdir(path) == 0;
}

int register_cleanup(const std::string& path) {
  if (path.size() >= PATH_MAX) return -1;
  Blocked b;
  install_handlers();
  for (int i = 0; i < max_slots; ++i) {
    Slot& s = slots[static_cast<std::size_t>(i)];
    if (s.used) continue;
    std::memcpy(s.path, path.c_str(), path.size() + 1);
    s.used = 1;
    return i;
  }
  return -1;
}

void update_cleanup(int slot, const std::string& path) {
  if (slot < 0 || slot >= max_slots || path.size() >= PATH_MAX) return;
  Blocked b;
  Slot& s = slots[static_cast<std::size_t>(slot)];
  std::memcpy(s.path, path.c_str(), path.size() + 1);
}

void unregister_cleanup(int slot) {
  if (slot < 0 || slot >= max_slots) return;
  Blocked b;
  slots[static_cast<std::size_t>(slot)].used = 0;
}

} // namespace coulomb2d::outputs::detail
