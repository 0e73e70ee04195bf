// Fig. 6 of F. Xia's paper built in code, solved with the exact Coulomb law, resampled on a
// uniform grid of its last period from the dense output, printed as CSV (stdout).
// The last lines ("# max_abs_x ...") are the analysis of that period: the same numbers as
//   coulomb2d run reproductions/scenes/fig6.toml --model exact --json
// because the scene and the recorded range are the same.
#include <coulomb2d/analysis.hpp>
#include <coulomb2d/scene.hpp>
#include <coulomb2d/scene_file.hpp> // validate_scene, SceneError
#include <coulomb2d/solve.hpp>
#include <coulomb2d/trajectory.hpp> // interpolate: the dense output, never across a switch
#include <coulomb2d/version.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

int main() {
  using namespace coulomb2d;
  Scene scene;
  scene.title = "Fig. 6 (in code): mu_s = mu_k = 0.4, beta 0.5, Omega 0.2, xi 1, phi_y = pi/4";
  scene.system.xi_x = 1.0; // the caption's zeta is the xi of Eqs. (10)-(12) (docs/physics.md)
  scene.system.xi_y = 1.0;
  scene.system.mu_s = 0.4;
  scene.system.mu_k = 0.4;
  scene.forcing.x = AxisForcing::harmonic(0.5, 0.2, 0.0);                  // beta, Omega, phi
  scene.forcing.y = AxisForcing::harmonic(0.5, 0.2, std::numbers::pi / 4); // 0.7853981633974483
  scene.run.model = Model::exact;
  scene.run.periods = 12;
  try {
    validate_scene(scene); // the rules of a scene file (docs/scene-files.md)
  } catch (const SceneError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }

  // Keep the last two periods, as `coulomb2d run` does without --out: the analysis needs one,
  // the periodic residual the one before.
  const double T = *statistics_period(scene);
  SolveOptions options;
  options.record_from = std::max(0.0, run_duration(scene) - 2.0 * T);
  const Solution sol = solve(scene, options);
  if (!sol.ok()) {
    std::fprintf(stderr, "error: %s stopped: %s\n", sol.solver.c_str(), sol.message.c_str());
    return 1;
  }
  const Analysis an = analyse(scene, sol);

  std::printf("# coulomb2d %s, %s, %s\n", COULOMB2D_VERSION_STRING, sol.solver.c_str(),
              scene.title.c_str());
  std::printf("t,x,y,vx,vy\n");
  const int n = 64; // points per period
  for (int k = 0; k <= n; ++k) {
    const double t = an.window.begin + (an.window.end - an.window.begin) * k / n;
    const State s = interpolate(sol, t);
    std::printf("%.15g,%.10g,%.10g,%.10g,%.10g\n", t, s[ix], s[iy], s[ivx], s[ivy]);
  }
  std::printf("# max_abs_x %.17g\n# max_abs_y %.17g\n# stops_per_period %.17g\n# orbit %s\n",
              an.max_abs_x, an.max_abs_y, an.stops_per_period, an.shape.orbit.c_str());
  return 0;
}
