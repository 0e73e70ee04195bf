#pragma once
// Runs gnuplot on a script file in a folder, without a shell: posix_spawnp with an argument
// vector, the folder as working directory, stderr into <script stem>.gnuplot.log (removed when
// empty). No user text ever reaches a command line.
#include <filesystem>
#include <string>

namespace coulomb2d::sweep {

/// True when gnuplot ran and exited 0; else `why` says what happened.
bool run_gnuplot(const std::filesystem::path& folder, const std::string& script, std::string& why);

} // namespace coulomb2d::sweep
