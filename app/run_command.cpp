// `coulomb2d run SCENE.toml`: simulate a scene, print or write its summary.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "commands.hpp"
#include "coulomb2d/output.hpp"
#include "coulomb2d/scene_file.hpp"
#include "coulomb2d/solve.hpp"

namespace fs = std::filesystem;

namespace coulomb2d::app {

namespace {

struct RunArgs {
  std::string scene;
  std::string model, method;
  std::optional<double> alpha, dt, rtol, atol, periods, duration;
  std::string out;
  bool json = false;
};

// Bad input: print it and return exit code 2.
int bad(const std::string& what) {
  std::cerr << "error: " << what << '\n';
  return 2;
}

std::optional<std::string> check_positive(const char* flag, const std::optional<double>& v) {
  if (v && !(std::isfinite(*v) && *v > 0))
    return std::string(flag) + " = " + std::to_string(*v) + ": must be a finite number > 0";
  return std::nullopt;
}

// --out DIR must be creatable: its parent an existing directory, DIR itself absent or a folder.
std::optional<std::string> check_out(const std::string& out) {
  if (out.empty()) return std::nullopt;
  std::error_code ec;
  const fs::path dir = fs::absolute(out, ec);
  if (ec) return "--out " + out + ": " + ec.message();
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    return "--out " + out + ": exists and is not a directory";
  const fs::path parent = dir.parent_path();
  if (!fs::is_directory(parent, ec))
    return "--out " + out + ": the parent folder " + parent.string() + " does not exist";
  if (::access(parent.c_str(), W_OK) != 0)
    return "--out " + out + ": the parent folder " + parent.string() + " is not writable";
  return std::nullopt;
}

// Writes the files into a staging folder beside DIR, then renames it: never half an output.
void write_out(const std::string& out, const Solution& sol, const nlohmann::json& summary) {
  const fs::path dir = fs::absolute(out);
  const fs::path stage = dir.string() + ".partial-" + std::to_string(::getpid());
  fs::create_directories(stage);
  write_trajectory_csv(stage / "trajectory.csv", sol);
  {
    std::ofstream f(stage / "summary.json");
    f << summary.dump(2) << '\n';
    if (!f) throw std::runtime_error("cannot write " + (stage / "summary.json").string());
  }
  if (!fs::exists(dir)) {
    fs::rename(stage, dir);
    return;
  }
  for (const auto& e : fs::directory_iterator(stage))
    fs::rename(e.path(), dir / e.path().filename());
  fs::remove(stage);
}

int run(const RunArgs& a) {
  Scene scene;
  try {
    scene = read_scene(a.scene);
  } catch (const SceneError& e) {
    return bad(e.what());
  }
  for (auto [flag, v] : {std::pair{"--alpha", a.alpha},
                         {"--dt", a.dt},
                         {"--rtol", a.rtol},
                         {"--atol", a.atol},
                         {"--periods", a.periods},
                         {"--duration", a.duration}})
    if (auto why = check_positive(flag, v)) return bad(a.scene + ": " + *why);
  if (!a.model.empty()) {
    if (a.model == "moreau") {
      scene.run.model = Model::exact;
      scene.run.method = Method::moreau;
    } else if (auto m = parse_model(a.model)) {
      if (*m != scene.run.model) scene.run.method = Method::automatic;
      scene.run.model = *m;
    } else {
      return bad("--model " + a.model + ": allowed: xia, xia-isotropic, exact, moreau");
    }
  }
  if (!a.method.empty()) {
    auto m = parse_method(a.method);
    if (!m)
      return bad("--method " + a.method +
                 ": allowed: auto, dopri5, rk4, rosenbrock4, event, moreau");
    scene.run.method = *m;
  }
  if (a.alpha) scene.run.alpha = *a.alpha;
  if (a.dt) scene.run.dt = *a.dt;
  if (a.rtol) scene.run.rtol = *a.rtol;
  if (a.atol) scene.run.atol = *a.atol;
  if (a.periods) scene.run.periods = *a.periods;
  if (a.duration) scene.run.duration = *a.duration;
  try {
    validate_scene(scene); // the overrides obey the scene rules too
  } catch (const SceneError& e) {
    return bad(std::string(e.what()) + " (after the command-line overrides)");
  }
  if (auto why = check_out(a.out)) return bad(*why);

  SolveOptions options;
  const double T = statistics_period(scene).value_or(run_duration(scene));
  // Without --out only the last two periods are kept: the analysis needs one and the residual.
  if (a.out.empty()) options.record_from = std::max(0.0, run_duration(scene) - 2.0 * T);
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  if (tty) options.progress = [](double f) { std::fprintf(stderr, "\r  %5.1f %%", 100.0 * f); };
  const Solution sol = solve(scene, options);
  if (tty) std::fprintf(stderr, "\r          \r");
  const Analysis an = analyse(scene, sol);
  const nlohmann::json summary = summary_json(scene, sol, an, false);
  if (!a.out.empty()) {
    try {
      write_out(a.out, sol, summary_json(scene, sol, an, true));
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << '\n';
      return 1;
    }
  }
  if (a.json) {
    std::cout << summary.dump() << '\n';
  } else {
    std::cout << scene.title << "\n  " << sol.solver << ": " << to_string(sol.status) << ' '
              << sol.message << "\n  orbit " << an.shape.orbit << ", max|x| " << an.max_abs_x
              << ", max|y| " << an.max_abs_y << ", stops/period " << an.stops_per_period << " (x "
              << an.stops_x_per_period << ", y " << an.stops_y_per_period << "), stick fraction "
              << an.stick_fraction << ", steady " << (an.steady ? "yes" : "no") << " (residual "
              << an.steady_residual << ")\n";
  }
  return sol.ok() ? 0 : 1;
}

} // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Simulate a scene file and summarise the last period");
  cmd->add_option("scene", a->scene, "Scene file (TOML; keys: docs/scene-files.md)")->required();
  cmd->add_option("--model", a->model, "Override run.model: xia | xia-isotropic | exact | moreau");
  cmd->add_option("--method", a->method,
                  "Override run.method: auto | dopri5 | rk4 | rosenbrock4 | event | moreau");
  cmd->add_option("--alpha", a->alpha, "Override run.alpha (Xia's sech parameter, > 0)");
  cmd->add_option("--dt", a->dt, "Override run.dt (fixed step of rk4 and moreau, > 0)");
  cmd->add_option("--rtol", a->rtol, "Override run.rtol (adaptive methods)");
  cmd->add_option("--atol", a->atol, "Override run.atol (adaptive methods)");
  cmd->add_option("--periods", a->periods, "Override run.periods (> 0)");
  cmd->add_option("--duration", a->duration, "Override run.duration (time units, > 0)");
  cmd->add_option("--out", a->out, "Write trajectory.csv and summary.json into this folder");
  cmd->add_flag("--json", a->json, "Print exactly one JSON object (the summary) on stdout");
  cmd->footer("Exit codes: 0 finished, 1 the run failed (status in the summary), 2 bad input.\n"
              "Progress is shown on stderr when it is a terminal.");
  cmd->callback([a, &exit_code] { exit_code = run(*a); });
}

} // namespace coulomb2d::app
