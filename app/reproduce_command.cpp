// `coulomb2d reproduce FIGURE`: runs one paper reproduction (reproductions/).
#include <iostream>

#include "commands.hpp"

namespace coulomb2d::app {

void add_reproduce_command(CLI::App& app, int& exit_code) {
  auto figure = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("reproduce", "Reproduce one figure of the paper");
  cmd->add_option("figure", *figure, "fig3 | fig4 | fig5 | fig6 | fig7 | fig8 | denhartog")
      ->required();
  cmd->add_option("--out", *out, "Output folder");
  cmd->callback([&exit_code, figure] {
    std::cerr << "error: reproduce " << *figure
              << ": the reproductions are not built yet (issue 5)\n";
    exit_code = 2;
  });
}

} // namespace coulomb2d::app
