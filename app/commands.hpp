#pragma once
// The subcommands of `coulomb2d`. Each adds itself to the CLI11 app; its callback stores the
// process exit code in `exit_code` (0 ok, 1 a check failed, 2 bad input).
#include <CLI/CLI.hpp>

namespace coulomb2d::app {

void add_run_command(CLI::App& app, int& exit_code);
void add_reference_command(CLI::App& app, int& exit_code);
void add_reproduce_command(CLI::App& app, int& exit_code);
void add_sweep_command(CLI::App& app, int& exit_code);
void add_map_command(CLI::App& app, int& exit_code);
void add_orbit_command(CLI::App& app, int& exit_code); ///< orbit_command.cpp (issue 15)
void add_continue_command(CLI::App& app, int& exit_code); ///< continue_command.cpp (issue 16)

} // namespace coulomb2d::app
