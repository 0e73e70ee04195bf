// solve(): the model picks the solver; a collinear exact scene runs the 1-D closed form.
#include "coulomb2d/solve.hpp"

namespace coulomb2d {

Solution solve(const Scene& scene, const SolveOptions& options) {
  // An invalid scene is refused with the scene reader's error (SceneError), once per solve:
  // 2.2 us, against 147 us for Xia's model over one time unit and 4.8 ms for one period of
  // Fig. 6, exact (measured side by side, one process, -O2).
  validate_scene(scene);
  if (scene.run.model != Model::exact) return solve_xia(scene, options);
  if (effective_method(scene.run) == Method::moreau) return solve_exact_moreau(scene, options);
  // Model only what the scene requires: motion that stays on a line is a 1-D problem.
  // (The closed-form slides need harmonic forcing; a time series runs the event solver.)
  if (scene.forcing.harmonic_only() && collinear_direction(scene))
    return solve_exact_analytic_1d(scene, options);
  return solve_exact_event(scene, options);
}

} // namespace coulomb2d
