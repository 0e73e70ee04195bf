#pragma once
// The stability of a figure's orbit (issue 15): the periodic orbit of the exact law found by
// Newton's method on the period map (coulomb2d::orbits), its Floquet multipliers, spectral radius,
// verdict and the kind near the unit circle, written to results.json ("stability") and checked:
//   <prefix>_orbit_converged          Newton converged (|P(s*) - s*| within its tolerance)
//   <prefix>_orbit_is_the_run's       the fixed point against the figure's own exact run at its
//                                     window start (the marching run reached the orbit)
//   <prefix>_orbit_zero_multipliers   with a full stop: the two smallest |mu| below 1e-12
//   <prefix>_circle_multipliers       the rotating-force circle: all four against the closed form
//   <prefix>_circle_liouville         ... log det M = -(2 xi + mu_k/(A Omega)) T
//   <prefix>_den_hartog_det           Den Hartog's non-stop orbit: the in-line determinant
// Xia's models at the figure's alpha get their multipliers beside the exact ones (no checks:
// reproductions/common/stability.cpp; the convergence in alpha is tested in tests/orbits).
#include "repro.hpp"
#include "scene_runs.hpp"

namespace coulomb2d::repro {

/// The stability of the exact run's orbit with the checks above; returns the json entry.
json add_stability(Results&, const std::string& prefix, const Run& exact);
/// The same for a figure's runs: the exact orbit checked, Xia's two weights beside it.
json add_stability(Results&, const std::string& prefix, const SceneRuns& runs);

} // namespace coulomb2d::repro
