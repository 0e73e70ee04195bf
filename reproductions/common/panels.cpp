// The standard panels of one scene (panels.hpp).
#include "panels.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <numbers>
#include <sstream>

namespace coulomb2d::repro {

double tick_step(double range, int ticks) {
  if (!(range > 0) || !std::isfinite(range) || ticks < 1) return 0.0;
  const double raw = range / ticks;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

namespace {

// The extent of the motion drawn: the ranges of x and y and the largest speed over the samples of
// every series in its window.
struct Extent {
  double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min;
  double y_min = x_min, y_max = -x_min;
  double speed = 0.0;
  bool moves() const { return speed > 0 || x_max > x_min || y_max > y_min; }
};

Extent extent(const std::vector<PanelSeries>& series) {
  Extent e;
  for (const PanelSeries& p : series) {
    const Interval w = plot_window(*p.run);
    for (const Sample& s : p.run->sol.samples) {
      if (!(s.t >= w.begin && s.t <= w.end)) continue;
      e.x_min = std::min(e.x_min, s.state[ix]);
      e.x_max = std::max(e.x_max, s.state[ix]);
      e.y_min = std::min(e.y_min, s.state[iy]);
      e.y_max = std::max(e.y_max, s.state[iy]);
      e.speed = std::max(e.speed, norm(velocity(s.state)));
    }
  }
  return e;
}

// The colours and dash types of the runs that are not the reference, in order.
struct Style {
  const char* colour;
  int dash;
};
constexpr Style styles[] = {{"#d62728", 2}, {"#1f77b4", 3}, {"#2ca02c", 4},
                            {"#ff7f0e", 5}, {"#9467bd", 2}, {"#8c564b", 3}};

} // namespace

std::string draw_scene_panels(const fs::path& out, const std::vector<PanelSeries>& series,
                              const std::string& stem, const std::string& title, bool title_markup,
                              const std::string& subtitle, const std::string& caption,
                              PanelData data) {
  if (series.empty()) return "no run to draw";
  DataFile d(out / (stem + ".dat"));
  std::vector<int> blocks;
  for (const PanelSeries& p : series)
    blocks.push_back(data == PanelData::samples ? samples_block(d, *p.run, p.label)
                                                : trajectory_block(d, *p.run, p.label));
  const int ic = d.block("limit circle mu_s", "Fx Fy");
  const double mu_s = series.front().run->scene.system.mu_s;
  for (int j = 0; j <= 360; ++j) {
    const double a = 2 * std::numbers::pi * j / 360;
    d.row({mu_s * std::cos(a), mu_s * std::sin(a)});
  }
  try {
    d.write();
  } catch (const std::exception& e) {
    return e.what();
  }

  // Drawing order: the others first, the reference last (on top).
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < series.size(); ++i)
    if (!series[i].reference) order.push_back(i);
  for (std::size_t i = 0; i < series.size(); ++i)
    if (series[i].reference) order.push_back(i);

  const std::string f = "'" + d.name() + "'";
  const Extent ext = extent(series);
  std::ostringstream gp;
  bool first_panel = true;
  // One panel's plot command: `first` (drawn beneath), then every series with columns `cols`, as
  // lines or as points.
  auto plot = [&](const std::string& cols, bool points, const std::string& first = "") {
    gp << "plot " << first;
    std::size_t k = 0;
    for (std::size_t n = 0; n < order.size(); ++n) {
      const std::size_t i = order[n];
      const PanelSeries& p = series[i];
      gp << (n ? ", " : "") << f << " index " << blocks[i] << " u " << cols;
      if (p.reference) {
        gp << (points ? " w p pt 7 ps 0.15" : " w l lw 1.2") << " lc rgb 'black'";
      } else {
        const Style& s = styles[k++ % std::size(styles)];
        gp << (points ? " w p pt 7 ps 0.8" : " w l lw 2.6 dt " + std::to_string(s.dash))
           << " lc rgb '" << s.colour << "'";
      }
      gp << " t " << (first_panel ? gnuplot_text(p.label) : std::string("''"));
    }
    if (first_panel) // the limit mu_s of two panels, in the one key
      gp << ", NaN w l dt 4 lc rgb 'gray40' t 'limit {/Symbol m}_s'";
  };
  // A run at rest leaves the phase and orbit panels empty (one point): they say so.
  // Its ranges are set (one unit around the rest position) so that gnuplot need not widen an
  // empty range: `x_axis`/`y_axis` name what each axis shows ('x', 'y', 'v' a velocity, 0 time).
  auto no_motion = [&](char x_axis, char y_axis) {
    if (ext.moves()) return;
    auto range = [&](char axis, char what) {
      const double c = what == 'x' ? ext.x_min : what == 'y' ? ext.y_min : 0.0;
      if (what)
        gp << "set " << axis << "range [" << fmt(c - 1, 17) << ":" << fmt(c + 1, 17) << "]\n";
    };
    range('x', x_axis);
    range('y', y_axis);
    gp << "set label 1 'no motion: at rest at (x, y) = (" << fmt(ext.x_min, 4) << ", "
       << fmt(ext.y_min, 4) << ")' at graph 0.5, 0.62 center font ',9'\n";
  };
  auto end_panel = [&] {
    gp << "\nunset label 1\nset autoscale xy\n";
    if (first_panel) gp << "unset key\n";
    first_panel = false;
  };

  std::string full_title = gnuplot_text(title);
  if (!subtitle.empty()) full_title += " . \"\\n\" . " + gnuplot_text(subtitle);
  // Room below the panels for the one key; each panel's own margins inside the layout.
  gp << "set multiplot layout 2,4 title " << full_title
     << (title_markup ? " enhanced" : " noenhanced")
     << " font ',11' margins 0.045,0.99,0.12,0.9 spacing 0.06,0.11\n"
     << "set grid\nset key at screen 0.5, 0.008 center bottom horizontal maxrows 2 font ',9' "
        "samplen 4\nset offsets graph 0.02, graph 0.02, graph 0.04, graph 0.04\nset xlabel 't'\n";
  gp << "set title 'displacement x(t)'\nset ylabel 'x'\n";
  no_motion(0, 'x');
  plot("1:2", false);
  end_panel();
  gp << "set title 'displacement y(t)'\nset ylabel 'y'\n";
  no_motion(0, 'y');
  plot("1:3", false);
  end_panel();
  gp << "set title 'phase diagram (x, dx/dt)'\nset xlabel 'x'\nset ylabel 'dx/dt'\n";
  no_motion('x', 'v');
  plot("2:4", !ext.moves());
  end_panel();
  gp << "set title 'phase diagram (y, dy/dt)'\nset xlabel 'y'\nset ylabel 'dy/dt'\n";
  no_motion('y', 'v');
  plot("3:5", !ext.moves());
  end_panel();
  // The orbit keeps its aspect ratio; its ticks are spaced so that at most ~4 labels share the
  // narrow axis (they ran together at gnuplot's default spacing).
  gp << "set title 'orbit y against x'\nset xlabel 'x'\nset ylabel 'y'\nset size ratio -1\n";
  if (const double step = tick_step(ext.x_max - ext.x_min, 4); step > 0)
    gp << "set xtics " << fmt(step, 6) << "\n";
  no_motion('x', 'y');
  plot("2:3", !ext.moves());
  end_panel();
  gp << "set xtics autofreq\nset size noratio\n"
     << "set title 'friction locus and limit circle {/Symbol m}_s'\nset xlabel "
        "'F_{{/Symbol m}x}'\nset ylabel 'F_{{/Symbol m}y}'\nset size ratio -1\nset xtics "
     << fmt(tick_step(2.1 * mu_s, 4), 6) << "\n";
  // The limit circle beneath the runs.
  plot("6:7", true,
       f + " index " + std::to_string(ic) + " u 1:2 w l dt 4 lw 1.2 lc rgb 'gray40' t '', ");
  end_panel();
  gp << "set size noratio\nset xtics autofreq\nset title 'friction direction angle {/Symbol "
        "q}(t)'\nset xlabel 't'\n"
     << "set ylabel '{/Symbol q} [rad]'\nset yrange [-3.3:3.3]\nset ytics ('-{/Symbol p}' "
        "-pi, '-{/Symbol p}/2' -pi/2, '0' 0, '{/Symbol p}/2' pi/2, '{/Symbol p}' pi)\n";
  plot("1:9", true);
  end_panel();
  gp << "set yrange [*:*]\nset ytics autofreq\n"
     << "set title '|F_{/Symbol m}|(t) and the limit {/Symbol m}_s'\nset ylabel '|F_{/Symbol "
        "m}|'\n";
  plot("1:8", false);
  gp << ", " << fmt(mu_s, 17) << " w l dt 4 lc rgb 'gray40' t ''\n";
  end_panel();
  return render_gnuplot(out, stem, gp.str(), 1800, 900, caption);
}

bool scene_panels(Results& res, const std::vector<PanelSeries>& series, const std::string& stem,
                  const std::string& title, const std::string& caption) {
  const std::string why =
      draw_scene_panels(res.out(), series, stem, title, true, "", caption, PanelData::dense);
  if (!why.empty()) {
    res.check_true(stem + "_figure_drawn", false, Kind::quantitative,
                   "gnuplot could not draw " + stem + ": " + why + " (see " + stem +
                       ".gnuplot.log)");
    std::cerr << "error: gnuplot could not draw " << stem << ": " << why << '\n';
    return false;
  }
  res.figure(stem + ".png", stem + ".svg", caption);
  return true;
}

} // namespace coulomb2d::repro
