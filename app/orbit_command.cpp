// `coulomb2d orbit SCENE.toml`: the scene's periodic orbit and its stability (issue 15,
// docs/orbits.md).
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "coulomb2d/orbits/orbit_input.hpp"
#include "coulomb2d/orbits/orbit_json.hpp"
#include "coulomb2d/orbits/periodic_orbit.hpp"
#include "coulomb2d/scene_file.hpp"

namespace coulomb2d::app {

namespace {

struct OrbitArgs {
  std::string scene;
  std::string model, method;
  std::optional<double> rtol, alpha;
  long long multiple = 1;
  bool json = false, no_transverse = false;
  std::map<std::string, std::string> given; // the numbers as typed, by name, for messages
};

int bad(const std::string& what) {
  std::cerr << "error: " << what << '\n';
  return 2;
}

std::string complex_text(std::complex<double> m) {
  std::ostringstream s;
  s << std::setprecision(10) << m.real();
  if (m.imag() != 0.0) s << (m.imag() > 0 ? " + " : " - ") << std::abs(m.imag()) << " i";
  s << "  (|mu| " << std::abs(m) << ")";
  return s.str();
}

int run_orbit(const OrbitArgs& a) {
  // The flags as scene overrides, read once; the orbit's own rules (orbit_input.hpp), shared
  // with the Python module's coulomb2d.orbit().
  orbits::OrbitArguments args;
  if (!a.model.empty()) args.model = a.model;
  if (!a.method.empty()) args.method = a.method;
  args.alpha = a.alpha;
  args.rtol = a.rtol;
  args.multiple = a.multiple;
  args.transverse = !a.no_transverse;
  args.typed = a.given;
  orbits::OrbitInput in;
  try {
    in = orbits::orbit_input([&](const SceneOverrides& o) { return read_scene(a.scene, o); }, args);
  } catch (const SceneError& e) {
    return bad(e.what());
  }
  const Scene& scene = in.scene;
  const orbits::PeriodicOrbit orb = orbits::periodic_orbit(scene, in.options);
  if (a.json) {
    std::cout << orbits::orbit_json(scene, orb).dump() << '\n';
  } else {
    std::cout << scene.title << "\n  " << to_string(orb.model) << " (" << orb.solver
              << "): " << to_string(orb.status);
    if (!orb.message.empty()) std::cout << ": " << orb.message;
    std::cout << std::setprecision(10) << "\n  period " << orb.period << ", residual "
              << orb.residual << " (tolerance " << orb.residual_tolerance << "; scene solver "
              << orb.residual_solver << "), Newton iterations " << orb.newton_iterations
              << "\n  fixed point at t0 = " << orb.window_start << ": [" << orb.fixed_point[0]
              << ", " << orb.fixed_point[1] << ", " << orb.fixed_point[2] << ", "
              << orb.fixed_point[3] << "]";
    if (orb.section_time > 0.0) std::cout << " (Newton at t_s = " << orb.section_time << ")";
    std::cout << "\n  multipliers" << (orb.line ? " (in-line block)" : "") << ":\n";
    for (const auto& m : orb.multipliers) std::cout << "    " << complex_text(m) << '\n';
    std::cout << "  spectral radius " << orb.spectral_radius << ", "
              << (orb.stable ? "stable" : "not stable") << " (margin " << orb.stability_margin
              << "), critical: " << to_string(orb.critical)
              << "\n  differentiable: " << (orb.differentiable ? "yes" : "no") << " - "
              << orb.differentiable_reason << '\n';
    for (const auto& p : orb.transverse)
      std::cout << "    transverse growth at size " << p.size << ": " << p.growth << '\n';
    std::cout << "  stops per period " << orb.stops_per_period << ", stick fraction "
              << orb.stick_fraction << ", max|x| " << orb.max_abs_x << ", max|y| " << orb.max_abs_y
              << "\n  cost: " << orb.stats.rhs_calls << " rhs calls, "
              << orb.stats.periods_integrated << " periods integrated\n";
  }
  return orb.converged ? 0 : 1;
}

} // namespace

void add_orbit_command(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<OrbitArgs>();
  CLI::App* cmd =
      app.add_subcommand("orbit", "The scene's periodic orbit (Newton on the period map) and its "
                                  "Floquet multipliers (docs/orbits.md)");
  cmd->add_option("scene", a->scene, "Scene file (TOML; keys: docs/scene-files.md)")->required();
  cmd->add_option("--model", a->model, "Override run.model: xia | xia-isotropic | exact");
  cmd->add_option("--method", a->method,
                  "Override run.method (the marching run that starts Newton): auto | dopri5 | "
                  "rk4 | rosenbrock4 | event | moreau");
  CLI::Option* rtol =
      cmd->add_option("--rtol", a->rtol,
                      "The orbit integrator's tolerance (default: the scene's run.rtol or the "
                      "model's default)");
  CLI::Option* alpha =
      cmd->add_option("--alpha", a->alpha, "Override run.alpha (Xia's sech parameter, > 0)");
  cmd->add_option("--multiple", a->multiple, "k: the orbit's period is k statistics periods");
  cmd->add_flag("--no-transverse", a->no_transverse,
                "A line orbit (1-D motion) without its eight sideways 2-D probes: the in-line "
                "orbit and multipliers only, `stable` the in-line verdict (docs/orbits.md)");
  cmd->add_flag("--json", a->json, "Print exactly one JSON object on stdout");
  cmd->footer("Exit codes: 0 converged, 1 not converged (or the flow failed; the status says "
              "which), 2 bad input.");
  cmd->callback([a, rtol, alpha, &exit_code] {
    for (const auto& [name, opt] : {std::pair{"rtol", rtol}, {"alpha", alpha}})
      if (opt->count() > 0 && !opt->results().empty()) a->given[name] = opt->results().front();
    exit_code = run_orbit(*a);
  });
}

} // namespace coulomb2d::app
