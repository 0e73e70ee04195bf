#pragma once
// A figure's output folder, replaced whole or not at all (docs/outputs.md): the figure writes
// into a staging folder beside --out DIR, which is swapped in for DIR when the figure has written
// its results.json. Used by the figure executables and by `coulomb2d reproduce`.
#include <string_view>

#include "figures.hpp"

namespace coulomb2d::repro {

/// Runs `figure` with options.out staged: checks DIR first (exit 2 with a message on stderr when
/// it cannot be replaced: a user's files in it, not writable, a mount point, ...), runs the
/// figure with options.out = the staging folder and options.destination = DIR, and swaps the
/// staging folder in when the figure returned 0 or 1 and wrote results.json. Any other ending
/// (an exception, which propagates) leaves DIR as it was and no staging folder behind.
int run_figure_staged(FigureEntry figure, std::string_view name, ReproOptions options);

} // namespace coulomb2d::repro
