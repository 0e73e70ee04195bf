// StagedFolder: the destination holds the old output or the new one, never a mix, never a user's
// files deleted, and no staging folder is left behind (exceptions, signals, killed processes,
// concurrent writers).
#include "coulomb2d/outputs/staged_folder.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

namespace fs = std::filesystem;
using namespace coulomb2d::outputs;

namespace {

class StagedFolderTest : public ::testing::Test {
protected:
  void SetUp() override {
    base_ = fs::temp_directory_path() /
            ("coulomb2d-staged-" + std::to_string(::getpid()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(base_);
    fs::create_directories(base_);
    dir_ = base_ / "out";
  }
  void TearDown() override { fs::remove_all(base_); }

  // Everything in base_ but the destination itself: must stay empty (no staging debris).
  std::vector<std::string> debris() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(base_))
      if (e.path() != dir_ && e.path().filename().string().rfind("user", 0) != 0)
        out.push_back(e.path().filename().string());
    return out;
  }

  // A folder `name` in base_ holding the staging marker of process `pid` started at `start`.
  fs::path marked_folder(const std::string& name, long pid, unsigned long long start) const;
  // stale_staging_folders finds exactly `dead`, and the next staged folder removes it.
  void expect_only_stale_is_removed(const fs::path& dead) const;

  fs::path base_, dir_;
};

FolderRules rules() {
  return {"a test", {}};
}

void write(const fs::path& f, const std::string& text) {
  std::ofstream(f) << text;
}

std::string read(const fs::path& f) {
  std::ifstream in(f);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string first_line(const char* file) {
  std::ifstream f(file);
  std::string l;
  std::getline(f, l);
  return l;
}

// The marker a staging folder of process `pid` (started at `start`) would hold.
std::string marker_of(long pid, unsigned long long start) {
  char ns[256] = {};
  const ssize_t n = ::readlink("/proc/self/ns/pid", ns, sizeof ns - 1);
  return "pid " + std::to_string(pid) + "\nstart " + std::to_string(start) + "\nboot " +
         first_line("/proc/sys/kernel/random/boot_id") + "\nns " +
         std::string(ns, n > 0 ? static_cast<std::size_t>(n) : 0) + "\n";
}

unsigned long long start_time(long pid) {
  std::string line = first_line(("/proc/" + std::to_string(pid) + "/stat").c_str());
  std::istringstream rest(line.substr(line.rfind(')') + 1));
  std::string f;
  for (int i = 3; i <= 21; ++i) rest >> f;
  unsigned long long t = 0;
  rest >> t;
  return t;
}

// A dead process: a child that has exited (its start time read while it is a zombie), as the
// PID and start time a staging marker would record.
std::pair<pid_t, unsigned long long> dead_child() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::usleep(10000);
  const unsigned long long start = start_time(child);
  int status = 0;
  ::waitpid(child, &status, 0);
  return {child, start};
}

} // namespace

fs::path StagedFolderTest::marked_folder(const std::string& name, long pid,
                                         unsigned long long start) const {
  const fs::path dir = base_ / name;
  fs::create_directories(dir);
  write(dir / staging_marker_name, marker_of(pid, start));
  return dir;
}

void StagedFolderTest::expect_only_stale_is_removed(const fs::path& dead) const {
  const auto stale = stale_staging_folders(dir_);
  ASSERT_EQ(stale.size(), 1u);
  EXPECT_EQ(stale.front(), dead);
  { StagedFolder s(dir_, rules()); }
  EXPECT_FALSE(fs::exists(dead));
}

TEST_F(StagedFolderTest, ANewFolderAppearsWholeAtCommit) {
  StagedFolder s(dir_, rules());
  EXPECT_EQ(s.path(), base_ / ("out.partial-" + std::to_string(::getpid())));
  EXPECT_TRUE(fs::is_directory(s.path()));
  EXPECT_FALSE(fs::exists(dir_)) << "nothing at the destination before the commit";
  write(s.path() / "a.txt", "new");
  fs::create_directories(s.path() / "sub");
  write(s.path() / "sub" / "b.txt", "new b");
  s.commit();
  EXPECT_EQ(read(dir_ / "a.txt"), "new");
  EXPECT_EQ(read(dir_ / manifest_name),
            "coulomb2d output folder, written by a test\na.txt\nsub/b.txt\n");
  EXPECT_FALSE(fs::exists(dir_ / staging_marker_name));
  EXPECT_TRUE(debris().empty()) << debris().front();
}

TEST_F(StagedFolderTest, AnEarlierOutputIsReplacedWhole) {
  {
    StagedFolder s(dir_, rules());
    write(s.path() / "old-only.txt", "old");
    write(s.path() / "a.txt", "old");
    s.commit();
  }
  StagedFolder s(dir_, rules());
  write(s.path() / "a.txt", "new");
  EXPECT_EQ(read(dir_ / "a.txt"), "old") << "the old output stays until the commit";
  s.commit();
  EXPECT_EQ(read(dir_ / "a.txt"), "new");
  EXPECT_FALSE(fs::exists(dir_ / "old-only.txt")) << "no file of the old output is mixed in";
  EXPECT_TRUE(debris().empty()) << debris().front();
}

TEST_F(StagedFolderTest, AUsersFilesAreNeverReplaced) {
  fs::create_directories(dir_);
  write(dir_ / "thesis.tex", "precious");
  try {
    StagedFolder s(dir_, rules());
    FAIL() << "a folder of someone else's files was accepted";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("not an earlier output"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read(dir_ / "thesis.tex"), "precious");
  EXPECT_TRUE(debris().empty()) << debris().front();
  // A file added to one of our outputs is not ours either.
  fs::remove_all(dir_);
  {
    StagedFolder s(dir_, rules());
    write(s.path() / "a.txt", "ours");
    s.commit();
  }
  write(dir_ / "notes.txt", "mine");
  EXPECT_THROW(StagedFolder(dir_, rules()), OutputError);
  EXPECT_EQ(read(dir_ / "notes.txt"), "mine");
  EXPECT_NE(check_destination(dir_, rules()).find("holds notes.txt"), std::string::npos);
}

TEST_F(StagedFolderTest, AnEarlierOutputWithoutManifestNeedsTheRule) {
  fs::create_directories(dir_);
  write(dir_ / "summary.json", "{}");
  EXPECT_FALSE(check_destination(dir_, rules()).empty());
  FolderRules legacy{"a test", [](const fs::path& d) { return fs::exists(d / "summary.json"); }};
  EXPECT_EQ(check_destination(dir_, legacy), "");
}

TEST_F(StagedFolderTest, BadDestinationsAreRefusedBeforeAnyWork) {
  write(base_ / "user-file", "x");
  for (const fs::path& bad : {fs::path(), base_ / "user-file", base_ / "user-file" / "x",
                              base_ / "absent" / "x", fs::path("/")}) {
    EXPECT_THROW(StagedFolder(bad, rules()), OutputError) << bad;
    EXPECT_FALSE(check_destination(bad, rules()).empty()) << bad;
  }
  EXPECT_EQ(read(base_ / "user-file"), "x");
  EXPECT_TRUE(debris().empty()) << debris().front();
}

TEST_F(StagedFolderTest, AnUncommittedStagingFolderIsRemoved) {
  {
    StagedFolder s(dir_, rules());
    write(s.path() / "half.txt", "half");
  } // e.g. an exception during the work
  EXPECT_FALSE(fs::exists(dir_));
  EXPECT_TRUE(debris().empty()) << debris().front();
}

TEST_F(StagedFolderTest, StaleStagingFoldersOfDeadProcessesAreRemoved) {
  const auto [child, child_start] = dead_child();
  const fs::path dead = marked_folder("out.partial-" + std::to_string(child), child, child_start);
  fs::create_directories(dead / "sub");
  write(dead / "sub" / "half.txt", "half");
  // A live process (our parent) and a reused PID (ours, with another start time).
  const fs::path alive = marked_folder("out.partial-" + std::to_string(::getppid()), ::getppid(),
                                       start_time(::getppid()));
  const fs::path unmarked = base_ / "out.partial-999999999";
  fs::create_directories(unmarked);
  expect_only_stale_is_removed(dead);
  EXPECT_TRUE(fs::exists(alive)) << "a live process's staging folder is not touched";
  EXPECT_TRUE(fs::exists(unmarked)) << "a folder without a marker proves nothing";
}

TEST_F(StagedFolderTest, AStagingFolderNeverAppearsWithoutItsMarker) {
  // It is made under a hidden name, marked, then renamed (a SIGKILL between mkdir and the marker
  // left a folder no later run could prove dead, tests/cli/hostile_outputs.py): the folder seen
  // under its own name has the marker, and nothing hidden is left.
  {
    StagedFolder s(dir_, rules());
    EXPECT_TRUE(fs::exists(s.path() / staging_marker_name));
    const fs::path hidden =
        base_ / (".out.partial-" + std::to_string(::getpid()) + std::string(".init"));
    EXPECT_FALSE(fs::exists(hidden));
  }
  EXPECT_TRUE(debris().empty()) << debris().front();
  // A hidden folder left by a writer killed before its rename: removed when its marker proves
  // the writer dead, kept without a marker.
  const auto [child, child_start] = dead_child();
  const fs::path dead =
      marked_folder(".out.partial-" + std::to_string(child) + ".init", child, child_start);
  const fs::path unmarked = base_ / ".out.partial-999999998.init";
  fs::create_directories(unmarked);
  expect_only_stale_is_removed(dead);
  EXPECT_TRUE(fs::exists(unmarked));
  fs::remove_all(unmarked);
}

TEST_F(StagedFolderTest, SigtermRemovesTheStagingFolder) {
  for (int sig : {SIGTERM, SIGINT, SIGHUP}) {
    const pid_t child = ::fork();
    if (child == 0) {
      StagedFolder s(dir_, rules());
      write(s.path() / "half.txt", "half");
      ::raise(sig);
      ::_exit(0); // not reached
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << "the signal ends the process";
    EXPECT_FALSE(fs::exists(dir_));
    EXPECT_TRUE(debris().empty()) << sig << ": " << debris().front();
  }
}

TEST_F(StagedFolderTest, ConcurrentWritersLeaveOneWholeOutputAndNoDebris) {
  std::vector<pid_t> children;
  for (int k = 0; k < 4; ++k) {
    const pid_t child = ::fork();
    if (child == 0) {
      try {
        StagedFolder s(dir_, rules());
        write(s.path() / "who.txt", std::to_string(k));
        write(s.path() / ("only-" + std::to_string(k) + ".txt"), "x");
        ::usleep(20000);
        s.commit();
      } catch (const std::exception&) {
        ::_exit(1);
      }
      ::_exit(0);
    }
    children.push_back(child);
  }
  for (pid_t c : children) {
    int status = 0;
    ::waitpid(c, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "every writer commits";
  }
  const std::string who = read(dir_ / "who.txt");
  ASSERT_FALSE(who.empty());
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir_)) files += e.path().filename() != manifest_name;
  EXPECT_EQ(files, 2) << "one writer's files, not a mix";
  EXPECT_TRUE(fs::exists(dir_ / ("only-" + who + ".txt")));
  EXPECT_TRUE(debris().empty()) << debris().front();
}
