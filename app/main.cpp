// coulomb2d: run scenes, evaluate the closed forms, reproduce the paper's figures.
#include <iostream>

#include "commands.hpp"
#include "coulomb2d/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"coulomb2d: the two-dimensional Coulomb friction oscillator (F. Xia's model, the "
               "exact set-valued law, closed-form references)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "coulomb2d " COULOMB2D_VERSION_STRING,
                       "Print the version (coulomb2d MAJOR.MINOR.PATCH) and exit");
  int exit_code = 0;
  coulomb2d::app::add_run_command(app, exit_code);
  coulomb2d::app::add_reference_command(app, exit_code);
  coulomb2d::app::add_reproduce_command(app, exit_code);
  coulomb2d::app::add_sweep_command(app, exit_code);
  coulomb2d::app::add_map_command(app, exit_code);
  coulomb2d::app::add_orbit_command(app, exit_code);
  coulomb2d::app::add_continue_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2; // bad command line: the same exit code as bad scene input
  }
  return exit_code;
}
