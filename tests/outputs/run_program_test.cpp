// run_program: arguments reach the program as they are (no shell), its output goes to the log,
// and a program that cannot start or fails says so.
#include "coulomb2d/outputs/run_program.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;
using coulomb2d::outputs::run_program;

namespace {

fs::path fresh_folder(const std::string& name) {
  const fs::path p = fs::temp_directory_path() /
                     ("coulomb2d-" + name + "-" + std::to_string(::getpid()) + "-O'Brien");
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string read(const fs::path& f) {
  std::ifstream in(f);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

} // namespace

TEST(RunProgram, ArgumentsAreNotInterpretedByAShell) {
  const fs::path dir = fresh_folder("spawn");
  const std::string hostile = "x'; touch PWNED; echo '$(touch PWNED2)`touch PWNED3`";
  const auto r = run_program({"printf", "%s|", hostile, "two words"}, dir, dir / "log.txt");
  EXPECT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(read(dir / "log.txt"), hostile + "|two words|");
  for (const char* f : {"PWNED", "PWNED2", "PWNED3"}) EXPECT_FALSE(fs::exists(dir / f)) << f;
  fs::remove_all(dir);
}

TEST(RunProgram, RunsInTheGivenFolderWithAQuoteInItsName) {
  const fs::path dir = fresh_folder("cwd");
  const auto r = run_program({"pwd"}, dir, dir / "log.txt");
  EXPECT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(read(dir / "log.txt"), fs::canonical(dir).string() + "\n");
  fs::remove_all(dir);
}

TEST(RunProgram, FailuresAreReported) {
  const fs::path dir = fresh_folder("fail");
  const auto missing = run_program({"coulomb2d-no-such-program"}, dir, dir / "log.txt");
  EXPECT_FALSE(missing.started);
  EXPECT_FALSE(missing.ok());
  EXPECT_NE(missing.error.find("cannot start"), std::string::npos) << missing.error;
  const auto status = run_program({"false"}, dir, dir / "log.txt");
  EXPECT_TRUE(status.started);
  EXPECT_EQ(status.exit_status, 1);
  EXPECT_FALSE(status.ok());
  const auto no_cwd = run_program({"true"}, dir / "absent", dir / "log.txt");
  EXPECT_FALSE(no_cwd.ok());
  fs::remove_all(dir);
}
