// `coulomb2d map MAP.toml`: a regime map over two axes with its boundaries refined (docs/sweeps.md,
// "Regime maps").
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "coulomb2d/outputs/run_program.hpp"
#include "coulomb2d/outputs/staged_folder.hpp"
#include "coulomb2d/scene_file.hpp"
#include "coulomb2d/sweep/map_output.hpp"
#include "coulomb2d/sweep/regime_map.hpp"

namespace fs = std::filesystem;

namespace coulomb2d::app {

namespace {

struct MapArgs {
  std::string file, out;
  std::optional<unsigned> threads;
  std::optional<double> refine;
  bool overwrite = false, quiet = false;
};

int bad(const std::string& what) {
  std::cerr << "error: " << what << '\n';
  return 2;
}

int run(const MapArgs& a) {
  if (a.threads && *a.threads == 0) return bad("--threads 0: must be an integer >= 1");
  if (a.refine && !(*a.refine >= 0 && *a.refine < 0.5))
    return bad("--refine " + std::to_string(*a.refine) + ": must be a number in [0, 0.5)");
  sweep::Sweep s;
  try {
    s = sweep::read_sweep(a.file);
  } catch (const SceneError& e) {
    return bad(e.what());
  }
  if (s.axes.size() != 2)
    return bad(a.file +
               ": axis: a regime map has exactly two [[axis]] tables (horizontal, then "
               "vertical); this file has " +
               std::to_string(s.axes.size()));
  sweep::MapSettings settings = s.map.value_or(sweep::MapSettings{});
  if (a.refine) settings.refine = *a.refine;
  const fs::path dir = a.out.empty() ? fs::path(a.file).stem() : fs::path(a.out);
  std::error_code ec;
  if (fs::exists(dir, ec) && !a.overwrite)
    return bad("--out " + dir.string() + ": exists; pass --overwrite to replace it");
  // Checked before any work, written into a staging folder beside DIR and swapped in whole.
  std::unique_ptr<outputs::StagedFolder> out;
  try {
    out = std::make_unique<outputs::StagedFolder>(dir, outputs::FolderRules{"coulomb2d map", {}});
  } catch (const outputs::OutputError& e) {
    return bad("--out " + std::string(e.what()));
  }

  const bool tty = !a.quiet && ::isatty(STDERR_FILENO) != 0;
  const sweep::RegimeMap m = sweep::compute_map(s, settings, a.threads.value_or(0), tty);
  nlohmann::json summary;
  outputs::ProgramResult plot;
  try {
    summary = sweep::write_map(s, settings, m, out->path(), {});
    const fs::path log = out->path() / "map.gnuplot.log";
    plot = outputs::run_program({"gnuplot", "map.gp"}, out->path(), log);
    if (plot.ok() && fs::file_size(log, ec) == 0) fs::remove(log, ec);
    out->commit();
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 3;
  }
  const bool rendered = plot.ok();
  std::cout << a.file << ": " << m.grid.size() << " points, " << m.boundary.size()
            << " boundary points refined (" << m.refinement_runs << " runs), "
            << summary["unresolved_boundary_points"].get<std::size_t>()
            << " unresolved (a run failed inside the edge: boundary.csv says why)\n";
  for (const auto& [name, n] : summary["regimes"].items())
    std::cout << "  " << name << ": " << n.get<std::size_t>() << '\n';
  std::cout << "  files: " << out->destination().string()
            << "/{map.png, map.svg, map.gp, map.dat, grid.csv, grid.jsonl, boundary.csv, "
               "map.json}\n";
  if (!rendered)
    std::cerr << "error: gnuplot did not draw map.gp (" << plot.error << "; see map.gnuplot.log)\n";
  const bool failed = summary["regimes"].contains("failed");
  return rendered && !failed ? 0 : 1;
}

} // namespace

void add_map_command(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<MapArgs>();
  CLI::App* cmd = app.add_subcommand(
      "map", "A regime map over the two axes of a sweep file, boundaries refined by bisection");
  cmd->add_option("sweep", a->file, "Sweep file with two [[axis]] tables (docs/sweeps.md)")
      ->required();
  cmd->add_option("--threads", a->threads, "Threads (default: all cores)");
  cmd->add_option("--refine", a->refine,
                  "Override map.refine: the bracket of a boundary point as a fraction of the "
                  "axis span (0: no refinement)");
  cmd->add_option("--out", a->out, "Output folder (default: the sweep file's name)");
  cmd->add_flag("--overwrite", a->overwrite, "Replace an existing output folder");
  cmd->add_flag("--quiet", a->quiet, "No progress line");
  cmd->footer("Exit codes: 0 done, 1 some points failed or gnuplot failed, 2 bad input, 3 the "
              "output could not be written.");
  cmd->callback([a, &exit_code] { exit_code = run(*a); });
}

} // namespace coulomb2d::app
