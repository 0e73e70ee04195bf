// The registry of the figure reproductions and the command line of their executables.
#include "figures.hpp"

#include <exception>
#include <iostream>
#include <string>

#include "output_folder.hpp"

namespace coulomb2d::repro {

FigureEntry find_figure(std::string_view name) {
  if (name == "fig3") return reproduce_fig3;
  if (name == "fig4") return reproduce_fig4;
  if (name == "fig5") return reproduce_fig5;
  if (name == "fig6") return reproduce_fig6;
  if (name == "fig7") return reproduce_fig7;
  if (name == "fig8") return reproduce_fig8;
  if (name == "denhartog") return reproduce_denhartog;
  if (name == "beyond_timeseries") return reproduce_beyond_timeseries;
  if (name == "map_denhartog") return reproduce_map_denhartog;
  if (name == "map_elliptic") return reproduce_map_elliptic;
  if (name == "shaw") return reproduce_shaw;
  if (name == "alpha_convergence") return reproduce_alpha_convergence;
  if (name == "frf") return reproduce_frf;
  return nullptr;
}

const char* figure_names() {
  return "fig3 | fig4 | fig5 | fig6 | fig7 | fig8 | denhartog | beyond_timeseries | "
         "alpha_convergence | map_denhartog | map_elliptic | shaw | frf";
}

int figure_main(std::string_view figure, int argc, char** argv, const char* default_out) {
  ReproOptions o;
  o.out = default_out;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--full") {
      o.full = true;
    } else if ((a == "--out" || a == "--scenes") && i + 1 < argc) {
      (a == "--out" ? o.out : o.scenes_dir) = argv[++i];
    } else if (a == "--help" || a == "-h") {
      std::cout << "usage: " << figure << " [--out DIR] [--full] [--scenes DIR]\n";
      return 0;
    } else {
      std::cerr << "error: " << figure << ": unknown argument " << a
                << " (usage: [--out DIR] [--full] [--scenes DIR])\n";
      return 2;
    }
  }
  const FigureEntry f = find_figure(figure);
  if (!f) {
    std::cerr << "error: unknown figure " << figure << '\n';
    return 2;
  }
  try {
    return run_figure_staged(f, figure, o);
  } catch (const std::exception& e) {
    std::cerr << "error: " << figure << ": " << e.what() << '\n';
    return 3;
  }
}

} // namespace coulomb2d::repro
