#pragma once
// The entry points of the figure reproductions: each runs its scenes, checks itself, writes its
// figures and results.json into options.out, and returns the exit code (0: no check failed).
#include <string_view>

#include "repro.hpp"

namespace coulomb2d::repro {

int reproduce_fig3(const ReproOptions&);
int reproduce_fig4(const ReproOptions&);
int reproduce_fig5(const ReproOptions&);
int reproduce_fig6(const ReproOptions&);
int reproduce_fig7(const ReproOptions&);
int reproduce_fig8(const ReproOptions&);
int reproduce_denhartog(const ReproOptions&);
int reproduce_beyond_timeseries(const ReproOptions&); ///< not a figure of the paper
int reproduce_alpha_convergence(const ReproOptions&); ///< not a figure: Xia against alpha
int reproduce_map_denhartog(const ReproOptions&);     ///< Den Hartog's regime map
int reproduce_map_elliptic(const ReproOptions&);      ///< elliptic forcing map
int reproduce_shaw(const ReproOptions&);              ///< Shaw's two-stop orbits, not in the paper
int reproduce_frf(const ReproOptions&);               ///< frequency responses by continuation

using FigureEntry = int (*)(const ReproOptions&);
/// The entry point of a figure by name ("fig3" ... "fig8", "denhartog", "beyond_timeseries",
/// "alpha_convergence", "map_denhartog", "map_elliptic", "shaw", "frf"); nullptr when unknown.
FigureEntry find_figure(std::string_view name);
/// "fig3 | fig4 | ... | shaw"
const char* figure_names();

/// The command line of a figure executable: [--out DIR] [--full] [--scenes DIR]. Default out:
/// `default_out`. Returns the exit code (2 on a bad command line, 3 on an exception).
int figure_main(std::string_view figure, int argc, char** argv, const char* default_out);

} // namespace coulomb2d::repro
