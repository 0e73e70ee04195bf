// `coulomb2d reproduce FIGURE [--out DIR] [--full]`: runs one paper reproduction (reproductions/),
// the same entry point as the figure's own executable.
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "commands.hpp"
#include "figures.hpp"
#include "output_folder.hpp"

namespace coulomb2d::app {

void add_reproduce_command(CLI::App& app, int& exit_code) {
  auto figure = std::make_shared<std::string>();
  auto out = std::make_shared<std::optional<std::string>>();
  auto full = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("reproduce", "Reproduce one figure of the paper");
  cmd->add_option("figure", *figure, repro::figure_names())->required();
  cmd->add_option("--out", *out,
                  "Output folder, replaced whole (default: <build>/reproductions/<figure>; "
                  "docs/outputs.md)");
  cmd->add_flag("--full", *full, "The full convergence study (alpha up to 1e7; minutes)");
  cmd->footer("Exit codes: 0 every check passed, 1 a check failed, 2 bad input, 3 an error.");
  cmd->callback([&exit_code, figure, out, full] {
    const repro::FigureEntry f = repro::find_figure(*figure);
    if (!f) {
      std::cerr << "error: reproduce " << *figure
                << ": unknown figure; allowed: " << repro::figure_names() << '\n';
      exit_code = 2;
      return;
    }
    if (*out && (*out)->empty()) {
      std::cerr << "error: reproduce " << *figure << ": --out \"\": an empty path; give the "
                << "output folder (or leave --out out for the default)\n";
      exit_code = 2;
      return;
    }
    repro::ReproOptions o;
    // Default: <build>/reproductions/<figure>, the build folder being the parent of bin/.
    std::error_code ec;
    const auto exe = std::filesystem::canonical("/proc/self/exe", ec);
    const auto build = ec ? std::filesystem::current_path() : exe.parent_path().parent_path();
    o.out = *out ? std::filesystem::path(**out) : build / "reproductions" / *figure;
    // The default's parent is ours to make; a folder the user names must have its parent.
    if (!*out) std::filesystem::create_directories(o.out.parent_path(), ec);
    o.full = *full;
    try {
      // The folder is replaced whole or not at all (output_folder.hpp).
      exit_code = repro::run_figure_staged(f, *figure, o);
    } catch (const std::exception& e) {
      std::cerr << "error: reproduce " << *figure << ": " << e.what() << '\n';
      exit_code = 3;
    }
  });
}

} // namespace coulomb2d::app
