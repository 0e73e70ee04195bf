#pragma once
// An output folder that is replaced whole or not at all (docs/outputs.md).
//
// The files are written into a staging folder beside the destination DIR (DIR.partial-PID, in
// the same parent, so on the same filesystem) that exists before the work starts; commit() swaps
// it in with one rename (renameat2 RENAME_EXCHANGE when DIR exists), so that DIR holds the old
// output or the new one, never a mix. Every check that can be made before the work is made in the
// constructor: DIR empty or an earlier output of this program (never a user's files), DIR and its
// parent writable, not immutable, DIR not a mount point. The staging folder is removed on every
// exit path: by the destructor, by SIGINT, SIGTERM and SIGHUP handlers, and (after SIGKILL) by
// the next StagedFolder beside the same DIR, which removes staging folders whose process is
// provably dead (PID, process start time and boot id recorded in the staging folder).
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace coulomb2d::outputs {

/// A destination that cannot be written, or a write that failed. what() names the folder, what
/// is wrong and what would be allowed.
class OutputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// The file in every output folder that marks it as ours and lists its files (one per line,
/// relative, after a first line naming the writer).
inline constexpr const char* manifest_name = ".coulomb2d-output";
/// The file in every staging folder that identifies its process (for the stale-folder cleanup).
inline constexpr const char* staging_marker_name = ".coulomb2d-staging";

struct FolderRules {
  /// Who writes, e.g. "coulomb2d run": the manifest's first line.
  std::string writer;
  /// Recognises an earlier output written before manifests existed (may be empty): called with a
  /// non-empty DIR that has no manifest; true lets it be replaced. Keep it narrow.
  std::function<bool(const std::filesystem::path&)> earlier_output;
};

class StagedFolder {
public:
  /// Checks `dir` and creates its staging folder (after removing stale ones beside it). Throws
  /// OutputError when `dir` cannot be replaced: empty path; exists and is not a folder; its parent
  /// missing or not a folder; not writable (permissions, a read-only filesystem, immutable or
  /// append-only); a mount point (another filesystem than its parent: no rename can replace it);
  /// not empty and not an earlier output (a manifest listing exactly its files, or
  /// rules.earlier_output).
  StagedFolder(std::filesystem::path dir, FolderRules rules);
  /// Removes the staging folder (and everything in it) unless committed.
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  /// The staging folder: write the output here.
  const std::filesystem::path& path() const { return staging_; }
  /// The destination DIR, absolute.
  const std::filesystem::path& destination() const { return dir_; }

  /// Writes the manifest of every file under path(), then swaps the staging folder in for the
  /// destination with one rename; the earlier output (when there was one) is removed. A DIR that
  /// changed in the meantime into something that is not an earlier output is left alone (throws).
  /// Throws OutputError; the staging folder is removed then too.
  void commit();
  /// Removes the staging folder now (what the destructor does).
  void discard() noexcept;

private:
  std::filesystem::path dir_, staging_;
  FolderRules rules_;
  bool committed_ = false;
  int slot_ = -1; // the signal-cleanup registration
};

/// Why `dir` could not be replaced by a StagedFolder with these rules (the constructor's checks,
/// without creating anything); empty when it could.
std::string check_destination(const std::filesystem::path& dir, const FolderRules& rules);

/// The staging folders beside `dir` whose process is provably dead (its PID gone, or alive with
/// another start time, or another boot); StagedFolder removes them. Exposed for tests.
std::vector<std::filesystem::path> stale_staging_folders(const std::filesystem::path& dir);

} // namespace coulomb2d::outputs
