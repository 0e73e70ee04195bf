#pragma once
// The standard panels of one scene (the paper's Figs. 4-8 layout, 2 x 4): x(t), y(t), the phase
// diagrams (x, x') and (y, y'), the orbit y against x, the friction locus with the limit circle
// mu_s, the friction direction angle theta(t) (Eq. 14) and |F_mu|(t), for any number of runs of
// the scene. Drawn by the reproductions (scene_runs.hpp) and by `coulomb2d run --plot`.
//
// How it reads: the reference run (the exact law) is drawn last, thin and black, on top of the
// other runs, which are wider and coloured beneath it, so that both stay visible where they agree;
// one shared key below the panels covers no data; a run without motion says so in the panels that
// would otherwise be empty.
#include <string>
#include <vector>

#include "repro.hpp"

namespace coulomb2d::repro {

struct PanelSeries {
  const Run* run = nullptr;
  std::string label;      ///< the key's text (gnuplot enhanced text, written by the caller)
  bool reference = false; ///< drawn last, black, on top of the others
};

enum class PanelData {
  dense,   ///< the dense output on an even grid of the window (trajectory_block)
  samples, ///< the run's own samples in the window (samples_block): what `run --plot` shows
};

/// Writes <out>/<stem>.dat (one block per series in the given order, then the limit circle) and
/// <stem>.gp, and renders <stem>.png and <stem>.svg. `title` is any text, quoted with
/// gnuplot_text; with `title_markup` false (a user's scene title) it is drawn as typed, with true
/// its gnuplot enhanced-text markup ({/Symbol b}) is rendered. `subtitle`: a second line, as typed.
/// Returns "" when drawn, else why not.
std::string draw_scene_panels(const fs::path& out, const std::vector<PanelSeries>& series,
                              const std::string& stem, const std::string& title, bool title_markup,
                              const std::string& subtitle, const std::string& caption,
                              PanelData data);

/// The same into a reproduction's folder: recorded as its figure, or as a failed check.
bool scene_panels(Results&, const std::vector<PanelSeries>& series, const std::string& stem,
                  const std::string& title, const std::string& caption);

/// A tick step for `range` that gives at most ~`ticks` ticks: 1, 2 or 5 times a power of ten.
double tick_step(double range, int ticks);

} // namespace coulomb2d::repro
