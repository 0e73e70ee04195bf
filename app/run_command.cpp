// `coulomb2d run SCENE.toml`: simulate a scene, print or write its summary.
//
// The order of work: the command line and the scene are checked, the --out folder is checked and
// its staging folder created (outputs/staged_folder.hpp), and only then the run starts; its files
// are written into the staging folder, which is swapped in for DIR at the end.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <tuple>

#include "commands.hpp"
#include "coulomb2d/output.hpp"
#include "coulomb2d/outputs/staged_folder.hpp"
#include "coulomb2d/resample.hpp"
#include "coulomb2d/run_budget.hpp"
#include "coulomb2d/scene_file.hpp"
#include "coulomb2d/solve.hpp"
#include "coulomb2d/trajectory_writer.hpp"
#include "plot_run.hpp"

namespace fs = std::filesystem;

namespace coulomb2d::app {

namespace {

struct RunArgs {
  std::string scene;
  std::string model, method;
  std::optional<double> alpha, dt, rtol, atol, periods, duration;
  std::optional<double> sample_dt; // --sample-dt: trajectory.csv on the grid t = k H
  std::optional<std::string> out;  // set (possibly to "") when --out was given
  std::optional<std::string> plot; // --plot DIR: the panels of every --model (plot_run.hpp)
  bool json = false;
  std::map<std::string, std::string> given; // the numbers as typed, by flag, for messages
};

// Bad input: print it and return exit code 2.
int bad(const std::string& what) {
  std::cerr << "error: " << what << '\n';
  return 2;
}

// ---- the scene and the command-line overrides -------------------------------------------------

// Reads the scene with the flags as overrides (scene_file.hpp): they go into the scene before it is
// validated, once; a refusal names the flag and echoes its value as typed. 0, or exit code 2.
int load_scene(const RunArgs& a, Scene& scene) {
  SceneOverrides o;
  if (!a.model.empty()) o.push_back({"run.model", a.model, "--model", a.model});
  if (!a.method.empty()) o.push_back({"run.method", a.method, "--method", a.method});
  for (auto [key, flag, v] : {std::tuple{"run.alpha", "--alpha", a.alpha},
                              {"run.dt", "--dt", a.dt},
                              {"run.rtol", "--rtol", a.rtol},
                              {"run.atol", "--atol", a.atol},
                              {"run.periods", "--periods", a.periods},
                              {"run.duration", "--duration", a.duration}})
    if (v) o.push_back({key, *v, flag, a.given.count(flag) ? a.given.at(flag) : ""});
  try {
    scene = read_scene(a.scene, o);
  } catch (const SceneError& e) {
    return bad(e.what());
  }
  return 0;
}

// ---- the output folder ----------------------------------------------------------------------

// `run --out` folders: the manifest's writer; an output of the days before manifests holds only
// summary.json and trajectory.csv (and may be replaced).
outputs::FolderRules run_output_rules() {
  return {"coulomb2d run", [](const fs::path& dir) {
            std::error_code ec;
            bool summary = false;
            for (const auto& e : fs::directory_iterator(dir, ec)) {
              const std::string name = e.path().filename().string();
              if (name == "summary.json" && e.is_regular_file(ec))
                summary = true;
              else if (name != "trajectory.csv" || !e.is_regular_file(ec))
                return false;
            }
            return summary && !ec;
          }};
}

void write_summary(const fs::path& staging, const nlohmann::json& summary) {
  const fs::path file = staging / "summary.json";
  std::ofstream f(file);
  f << summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
  f.flush();
  if (!f) throw std::runtime_error("cannot write " + file.string());
}

// ---- the human-readable summary -------------------------------------------------------------

void print_human(const Scene& scene, const Solution& sol, const Analysis& an) {
  const RunSettings& run = scene.run;
  const bool regularised = run.model != Model::exact;
  std::cout << scene.title << "\n  model " << to_string(run.model);
  if (regularised) std::cout << " (alpha " << run.alpha << ")";
  std::cout << ", method " << to_string(effective_method(run)) << ", solver " << sol.solver << ": "
            << to_string(sol.status);
  if (!sol.message.empty()) std::cout << " (" << sol.message << ")";
  std::cout << "\n  analysed: " << describe_window(scene, sol, an) << '\n';
  if (an.window_kind == WindowKind::none) return;
  std::cout << "  orbit " << (an.shape.orbit.empty() ? "not classified" : an.shape.orbit)
            << ", max|x| " << an.max_abs_x << ", max|y| " << an.max_abs_y;
  if (an.window_kind == WindowKind::short_run)
    std::cout << ", stops in the window " << an.stops_in_window << " (x " << an.stops_x_in_window
              << ", y " << an.stops_y_in_window << ")";
  else
    std::cout << ", stops/" << (an.window_kind == WindowKind::whole_run ? "window " : "period ")
              << an.stops_per_period << " (x " << an.stops_x_per_period << ", y "
              << an.stops_y_per_period << ")";
  std::cout << ", stick fraction " << an.stick_fraction << ", steady " << (an.steady ? "yes" : "no")
            << " (residual " << an.steady_residual << ")\n";
  if (regularised) {
    const double T =
        an.window.length() / (std::isfinite(an.window_periods) ? an.window_periods : 1.0);
    std::cout << "  stops are thresholded (a regularised model has no v = 0): speed below "
                 "stick_speed "
              << run.stick_speed << " x the window's peak speed (= " << an.stick_speed
              << ") for at least stick_min_duration " << run.stick_min_duration
              << " x T (= " << run.stick_min_duration * T << ")\n";
  }
}

int run(const RunArgs& a) {
  if (a.out && a.out->empty())
    return bad("--out \"\": an empty path; give the folder to write trajectory.csv and "
               "summary.json into");
  if (a.sample_dt && !a.out)
    return bad("--sample-dt sets the rows of trajectory.csv: it needs --out DIR");
  if (a.sample_dt && !(*a.sample_dt > 0.0 && std::isfinite(*a.sample_dt)))
    return bad("--sample-dt = " +
               (a.given.count("--sample-dt") ? a.given.at("--sample-dt") : std::string("?")) +
               ": must be a finite number > 0 (the spacing of trajectory.csv's rows)");
  // --plot: --model may be a list; the first model is the run the summary describes, each
  // other one a run of the same scene with that model (plot_run.hpp).
  std::vector<std::string> plot_models_list{a.model};
  if (a.plot) {
    std::string why;
    const auto m = plot_models(a.model, why);
    if (!m) return bad(why);
    plot_models_list = *m;
    if (a.plot->empty()) return bad("--plot \"\": an empty path; give the folder to draw into");
    std::error_code ec;
    if (a.out && fs::weakly_canonical(*a.out, ec) == fs::weakly_canonical(*a.plot, ec))
      return bad("--plot " + *a.plot + ": the same folder as --out; give two folders");
  }
  std::vector<Scene> scenes(plot_models_list.size());
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    RunArgs b = a;
    b.model = plot_models_list[i];
    if (const int rc = load_scene(b, scenes[i]); rc != 0) return rc;
  }
  const Scene& scene = scenes.front();

  // Only the last two periods are stored (the analysis needs one and the residual); with --out
  // the whole trajectory streams to trajectory.csv as it is computed. A run past the limits of
  // run_budget.hpp is refused before anything is made (docs/run.md).
  SolveOptions options;
  options.record_from = summary_record_from(scene);
  if (const auto why =
          check_run_budget(scene, {options.record_from, a.out.has_value(), a.sample_dt}))
    return bad(a.scene + ": " + *why);
  for (std::size_t i = 1; i < scenes.size(); ++i)
    if (const auto why = check_run_budget(scenes[i], {summary_record_from(scenes[i]), false, {}}))
      return bad(a.scene + " (--model " + plot_models_list[i] + "): " + *why);

  // The output folder is checked, and its staging folder made, before the run starts.
  std::unique_ptr<outputs::StagedFolder> out;
  if (a.out) {
    try {
      out = std::make_unique<outputs::StagedFolder>(*a.out, run_output_rules());
    } catch (const outputs::OutputError& e) {
      return bad("--out " + std::string(e.what()));
    }
  }
  std::unique_ptr<outputs::StagedFolder> plot;
  if (a.plot) {
    try {
      plot = std::make_unique<outputs::StagedFolder>(*a.plot, plot_folder_rules());
    } catch (const outputs::OutputError& e) {
      return bad("--plot " + std::string(e.what()));
    }
  }

  std::unique_ptr<TrajectoryCsvWriter> writer;
  std::unique_ptr<UniformResampler> resampler;
  if (out) {
    try {
      writer = std::make_unique<TrajectoryCsvWriter>(out->path() / "trajectory.csv",
                                                     a.sample_dt.has_value());
    } catch (const std::exception& e) {
      std::cerr << "error: --out " << *a.out << ": " << e.what() << '\n';
      return 3;
    }
    if (a.sample_dt) {
      resampler = std::make_unique<UniformResampler>(
          scene, *a.sample_dt, [w = writer.get()](const Sample& s, bool ev) { w->write(s, ev); });
      options.sink = resampler->sink();
    } else {
      options.sink = writer->sink();
    }
  }
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  if (tty) options.progress = [](double f) { std::fprintf(stderr, "\r  %5.1f %%", 100.0 * f); };
  const Solution sol = solve(scene, options);
  if (tty) std::fprintf(stderr, "\r          \r");
  const Analysis an = analyse(scene, sol);
  const nlohmann::json summary = summary_json(scene, sol, an, false);
  if (out) {
    try {
      writer->close();
      write_summary(out->path(), summary_json(scene, sol, an, true));
      out->commit();
    } catch (const std::exception& e) {
      std::cerr << "error: --out " << *a.out << ": " << e.what()
                << " (nothing was written; an earlier output is kept)\n";
      return 3;
    }
  }
  bool ok = sol.ok();
  std::vector<repro::Run> runs;
  if (plot) {
    runs.push_back({"", scene, sol, an, 0.0});
    for (std::size_t i = 1; i < scenes.size(); ++i) {
      SolveOptions o;
      o.record_from = summary_record_from(scenes[i]);
      Solution s = solve(scenes[i], o);
      Analysis n = analyse(scenes[i], s);
      ok = ok && s.ok();
      runs.push_back({"", scenes[i], std::move(s), std::move(n), 0.0});
    }
    std::string why;
    try {
      why = write_plot(plot->path(), a.scene, runs);
      if (why.empty()) plot->commit();
    } catch (const std::exception& e) {
      why = e.what();
    }
    if (!why.empty()) {
      std::cerr << "error: --plot " << *a.plot << ": the figure could not be drawn: " << why
                << " (nothing was written; an earlier plot is kept)\n";
      ok = false;
    }
  }
  if (a.json) // one object: the first model's summary (the others: DIR/summary_<model>.json)
    std::cout << summary.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
  else
    for (std::size_t i = 0; i < std::max<std::size_t>(1, runs.size()); ++i)
      print_human(runs.empty() ? scene : runs[i].scene, runs.empty() ? sol : runs[i].sol,
                  runs.empty() ? an : runs[i].an);
  return ok ? 0 : 1;
}

} // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Simulate a scene file and summarise the last period");
  cmd->add_option("scene", a->scene, "Scene file (TOML; keys: docs/scene-files.md)")->required();
  cmd->add_option(
      "--model", a->model,
      "Override run.model: xia | xia-isotropic | exact | moreau (with --plot a comma list)");
  cmd->add_option("--method", a->method,
                  "Override run.method: auto | dopri5 | rk4 | rosenbrock4 | event | moreau");
  std::vector<std::pair<std::string, CLI::Option*>> numbers{
      {"--alpha",
       cmd->add_option("--alpha", a->alpha, "Override run.alpha (Xia's sech parameter, > 0)")},
      {"--dt",
       cmd->add_option("--dt", a->dt, "Override run.dt (fixed step of rk4 and moreau, > 0)")},
      {"--rtol", cmd->add_option("--rtol", a->rtol, "Override run.rtol (adaptive methods)")},
      {"--atol", cmd->add_option("--atol", a->atol, "Override run.atol (adaptive methods)")},
      {"--periods", cmd->add_option("--periods", a->periods, "Override run.periods (> 0)")},
      {"--duration",
       cmd->add_option("--duration", a->duration, "Override run.duration (time units, > 0)")}};
  cmd->add_option("--out", a->out,
                  "Write trajectory.csv (streamed as the run computes it) and summary.json into "
                  "this folder (replaced whole: docs/outputs.md, docs/run.md)");
  cmd->add_option("--plot", a->plot,
                  "Draw the scene's panels (displacements, phase diagrams, orbit, friction locus, "
                  "theta, |F_mu|) into this folder as PNG, SVG, .dat and .gp; with --model "
                  "M,M2,... one run per model (docs/run.md, Plots)");
  numbers.push_back(
      {"--sample-dt",
       cmd->add_option("--sample-dt", a->sample_dt,
                       "With --out: trajectory.csv on the uniform grid t = k H from the dense "
                       "output, each switch as two extra rows (column event = 1; docs/run.md)")});
  cmd->add_flag("--json", a->json, "Print exactly one JSON object (the summary) on stdout");
  cmd->footer("Exit codes: 0 finished, 1 the run failed (status in the summary), 2 bad input "
              "(nothing run, nothing written), 3 the output could not be written.\n"
              "Progress is shown on stderr when it is a terminal.");
  cmd->callback([a, numbers, &exit_code] {
    for (const auto& [flag, opt] : numbers)
      if (opt->count() > 0 && !opt->results().empty()) a->given[flag] = opt->results().front();
    exit_code = run(*a);
  });
}

} // namespace coulomb2d::app
