// StagedFolder: checks before the work, a staging folder beside DIR, one rename to swap it in
// (staged_folder.hpp).
#include "coulomb2d/outputs/staged_folder.hpp"

#include <fcntl.h>
#include <linux/fs.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <string_view>

#include "process_identity.hpp"
#include "signal_cleanup.hpp"

namespace fs = std::filesystem;

namespace coulomb2d::outputs {

namespace {

std::string errno_text(int e) {
  return std::strerror(e);
}

// The absolute destination with symbolic links of its existing part resolved (an --out that is a
// link to a folder replaces the folder, not the link).
fs::path resolve(const fs::path& dir) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(dir, ec), ec);
  if (ec) p = fs::absolute(dir).lexically_normal();
  // "a/b/" names b: drop a trailing empty component.
  if (!p.has_filename() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
  return p;
}

// FS_IOC_GETFLAGS: immutable or append-only (chattr +i / +a). Empty when neither (or unknown).
std::string protected_flag(const fs::path& p) {
  const int fd = ::open(p.c_str(), O_RDONLY | O_NONBLOCK | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return {};
  int flags = 0;
  const bool got = ::ioctl(fd, FS_IOC_GETFLAGS, &flags) == 0;
  ::close(fd);
  if (!got) return {};
  if (flags & FS_IMMUTABLE_FL) return "immutable (chattr +i)";
  if (flags & FS_APPEND_FL) return "append-only (chattr +a)";
  return {};
}

std::string not_writable(const fs::path& p) {
  if (::access(p.c_str(), W_OK | X_OK) == 0) return {};
  const int e = errno;
  if (e == EROFS) return "is on a read-only filesystem";
  return "is not writable (" + errno_text(e) + ")";
}

// Every file under `root`, relative, sorted; folders are implied by their files, empty folders
// listed with a trailing '/'.
std::vector<std::string> files_under(const fs::path& root) {
  std::vector<std::string> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    const fs::path rel = it->path().lexically_relative(root);
    const std::string name = rel.string();
    if (name == manifest_name || name == staging_marker_name) continue;
    if (it->is_directory(ec) && !it->is_symlink(ec)) {
      if (fs::is_empty(it->path(), ec)) out.push_back(name + "/");
    } else {
      out.push_back(name);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The manifest's file list, or nullopt when there is no manifest (or it is not ours).
std::optional<std::set<std::string>> read_manifest(const fs::path& dir) {
  std::ifstream f(dir / manifest_name);
  if (!f) return std::nullopt;
  std::string line;
  if (!std::getline(f, line) || line.rfind("coulomb2d output folder", 0) != 0) return std::nullopt;
  std::set<std::string> files;
  while (std::getline(f, line))
    if (!line.empty()) files.insert(line);
  return files;
}

// What prevents the removal of an earlier output: a subfolder we cannot write or a protected file.
std::string unremovable(const fs::path& dir) {
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    if (it->is_symlink(ec)) continue;
    if (it->is_directory(ec)) {
      if (const std::string w = not_writable(it->path()); !w.empty())
        return it->path().string() + " " + w;
    }
    if (const std::string f = protected_flag(it->path()); !f.empty())
      return it->path().string() + " is " + f;
  }
  return {};
}

std::string staging_name_prefix(const fs::path& dir) {
  return dir.filename().string() + ".partial-";
}

// The staging folder is made under this hidden name, its marker written, then renamed to its
// own name: it never appears without the marker that lets a later run prove its writer dead (a
// SIGKILL between mkdir and the marker left a folder no run could remove). A kill within that
// window leaves the hidden folder, removed like a staging folder when its marker is complete.
std::string initial_name_prefix(const fs::path& dir) {
  return "." + staging_name_prefix(dir);
}
constexpr std::string_view initial_suffix = ".init";

bool all_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream f(file, std::ios::binary | std::ios::trunc);
  f << text;
  f.flush();
  if (!f) throw OutputError(file.string() + ": cannot write: " + errno_text(errno));
}

} // namespace

std::string check_destination(const fs::path& given, const FolderRules& rules) {
  if (given.empty()) return "an empty path: give the output folder";
  const fs::path dir = resolve(given);
  const std::string name = dir.filename().string();
  if (name.empty() || name == "." || name == ".." || dir == dir.root_path())
    return given.string() + ": cannot be replaced (it names no folder inside a parent)";
  const fs::path parent = dir.parent_path();
  std::error_code ec;
  const auto parent_status = fs::status(parent, ec);
  if (!fs::exists(parent_status))
    return given.string() + ": the parent folder " + parent.string() + " does not exist";
  if (!fs::is_directory(parent_status))
    return given.string() + ": " + parent.string() + " is not a folder";
  if (const std::string f = protected_flag(parent); !f.empty())
    return given.string() + ": the parent folder " + parent.string() + " is " + f;
  if (const std::string w = not_writable(parent); !w.empty())
    return given.string() + ": the parent folder " + parent.string() + " " + w;

  struct stat st = {};
  struct stat pst = {};
  if (::lstat(dir.c_str(), &st) != 0) {
    if (errno == ENOENT) return {}; // a new folder
    return given.string() + ": " + errno_text(errno);
  }
  if (!S_ISDIR(st.st_mode)) return given.string() + ": exists and is not a folder";
  if (::stat(parent.c_str(), &pst) == 0 && pst.st_dev != st.st_dev)
    return given.string() + ": is a mount point (another filesystem than its parent " +
           parent.string() + "), which no rename can replace; give a folder inside it, e.g. " +
           (given / "out").string();
  if (const std::string f = protected_flag(dir); !f.empty()) return given.string() + " is " + f;
  if (const std::string w = not_writable(dir); !w.empty()) return given.string() + " " + w;
  const std::vector<std::string> present = files_under(dir);
  if (present.empty() && !fs::exists(dir / manifest_name)) return {}; // an empty folder
  if (const auto listed = read_manifest(dir)) {
    for (const std::string& f : present)
      if (!listed->count(f))
        return given.string() + ": holds " + f + ", which coulomb2d did not write (it is not in " +
               manifest_name +
               "); refusing to replace the folder: move that file away or choose another folder";
  } else if (!(rules.earlier_output && rules.earlier_output(dir))) {
    return given.string() + ": is not empty and is not an earlier output of coulomb2d (no " +
           std::string(manifest_name) +
           " in it); refusing to replace it: choose a new or empty folder";
  }
  if (const std::string u = unremovable(dir); !u.empty())
    return given.string() + ": its earlier output cannot be removed: " + u;
  return {};
}

std::vector<fs::path> stale_staging_folders(const fs::path& given) {
  std::vector<fs::path> out;
  const fs::path dir = resolve(given);
  const std::string prefix = staging_name_prefix(dir);
  std::error_code ec;
  const std::string hidden = initial_name_prefix(dir);
  for (auto it = fs::directory_iterator(dir.parent_path(), ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    std::string pid;
    if (name.rfind(prefix, 0) == 0) {
      pid = name.substr(prefix.size());
    } else if (name.rfind(hidden, 0) == 0 && name.size() > hidden.size() + initial_suffix.size() &&
               name.compare(name.size() - initial_suffix.size(), initial_suffix.size(),
                            initial_suffix) == 0) {
      pid = name.substr(hidden.size(), name.size() - hidden.size() - initial_suffix.size());
    }
    if (!all_digits(pid)) continue;
    if (it->is_symlink(ec) || !it->is_directory(ec)) continue;
    std::ifstream f(it->path() / staging_marker_name);
    std::stringstream text;
    text << f.rdbuf();
    const auto who = detail::parse_identity(text.str());
    if (who && std::to_string(who->pid) == pid && detail::provably_dead(*who))
      out.push_back(it->path());
  }
  return out;
}

StagedFolder::StagedFolder(fs::path dir, FolderRules rules) : rules_(std::move(rules)) {
  if (const std::string why = check_destination(dir, rules_); !why.empty()) throw OutputError(why);
  dir_ = resolve(dir);
  std::error_code ec;
  for (const fs::path& stale : stale_staging_folders(dir_)) fs::remove_all(stale, ec);
  const detail::ProcessIdentity me = detail::self_identity();
  const fs::path staging =
      dir_.parent_path() / (staging_name_prefix(dir_) + std::to_string(me.pid));
  const fs::path initial =
      dir_.parent_path() /
      (initial_name_prefix(dir_) + std::to_string(me.pid) + std::string(initial_suffix));
  std::error_code exists_ec;
  if (fs::exists(staging, exists_ec))
    throw OutputError(dir.string() + ": cannot create the staging folder " + staging.string() +
                      ": " + errno_text(EEXIST) + " (this process is already writing into it)");
  if (::mkdir(initial.c_str(), 0777) != 0) {
    const int e = errno;
    throw OutputError(dir.string() + ": cannot create the staging folder " + initial.string() +
                      ": " + errno_text(e) +
                      (e == EEXIST ? " (this process is already writing into it)" : ""));
  }
  staging_ = initial; // (discard() removes it if what follows fails)
  slot_ = detail::register_cleanup(staging_.string());
  try {
    write_text(initial / staging_marker_name, detail::to_text(me));
    if (::rename(initial.c_str(), staging.c_str()) != 0)
      throw OutputError(dir.string() + ": cannot rename the staging folder " + initial.string() +
                        " to " + staging.string() + ": " + errno_text(errno));
  } catch (...) {
    discard();
    throw;
  }
  staging_ = staging;
  detail::update_cleanup(slot_, staging_.string());
}

StagedFolder::~StagedFolder() {
  discard();
}

void StagedFolder::discard() noexcept {
  if (!committed_ && !staging_.empty()) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
  detail::unregister_cleanup(slot_);
  slot_ = -1;
}

void StagedFolder::commit() {
  if (committed_) return;
  try {
    std::string manifest = "coulomb2d output folder, written by " + rules_.writer + "\n";
    for (const std::string& f : files_under(staging_)) manifest += f + "\n";
    write_text(staging_ / manifest_name, manifest);

    bool swapped = false; // true: staging_ now holds the earlier output
    if (::rename(staging_.c_str(), dir_.c_str()) == 0) {
      // a new folder (or an empty one: rename replaces an empty folder)
    } else if (errno == EEXIST || errno == ENOTEMPTY) {
      // DIR holds an earlier output (checked before the work; checked again now: another run may
      // have written it meanwhile, or a user may have put files into it).
      // A concurrent writer's swap (RENAME_EXCHANGE, then removing the output it replaced) can
      // make one reading of DIR mix two outputs' listings and manifests; that passes within
      // milliseconds, a user's file does not: the check is read again before it refuses
      // (outputs.StagedFolderTest.ConcurrentWritersLeaveOneWholeOutputAndNoDebris: 12 failures in
      // 300 repetitions without this, 0 in 1000 with it).
      std::string why = check_destination(dir_, rules_);
      for (int attempt = 1; !why.empty() && attempt <= 8; ++attempt) {
        ::usleep(5000 * attempt);
        why = check_destination(dir_, rules_);
      }
      if (!why.empty())
        throw OutputError(why + " (it changed during the run; the new output was not written)");
      if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, dir_.c_str(), RENAME_EXCHANGE) == 0) {
        swapped = true;
      } else if (errno == EINVAL || errno == ENOSYS) {
        // No RENAME_EXCHANGE on this filesystem: two renames; DIR is briefly absent, never mixed.
        const fs::path old = dir_.string() + ".old-" + std::to_string(::getpid());
        if (::rename(dir_.c_str(), old.c_str()) != 0)
          throw OutputError(dir_.string() +
                            ": cannot move the earlier output aside: " + errno_text(errno));
        detail::update_cleanup(slot_, old.string()); // a signal now removes the old output
        if (::rename(staging_.c_str(), dir_.c_str()) != 0) {
          const int e = errno;
          ::rename(old.c_str(), dir_.c_str()); // put the earlier output back
          detail::update_cleanup(slot_, staging_.string());
          throw OutputError(dir_.string() +
                            ": cannot rename the staging folder into place: " + errno_text(e));
        }
        staging_ = old;
        swapped = true;
      } else {
        throw OutputError(dir_.string() + ": cannot swap the new output in: " + errno_text(errno));
      }
    } else {
      throw OutputError(dir_.string() +
                        ": cannot rename the staging folder into place: " + errno_text(errno));
    }
    committed_ = true;
    ::unlink((dir_ / staging_marker_name).c_str());
    std::error_code ec;
    if (swapped) {
      fs::remove_all(staging_, ec); // the earlier output
      if (ec)
        throw OutputError("the new output is in " + dir_.string() +
                          ", but the earlier one could not be removed from " + staging_.string() +
                          ": " + ec.message());
    }
    detail::unregister_cleanup(slot_);
    slot_ = -1;
  } catch (...) {
    if (!committed_) discard();
    throw;
  }
}

} // namespace coulomb2d::outputs
