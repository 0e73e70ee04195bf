#pragma once
// The JSON of `coulomb2d orbit --json` (keys: docs/orbits.md, "The orbit summary").
#include <nlohmann/json.hpp>

#include "coulomb2d/orbits/periodic_orbit.hpp"

namespace coulomb2d::orbits {

/// One object: model, period, fixed_point [x, y, vx, vy] at t0, residual, newton_iterations,
/// converged, multipliers [{re, im, abs}], spectral_radius, stable, differentiable (bool) with
/// differentiable_reason, stops_per_period, max_abs_x, max_abs_y, stats {rhs_calls,
/// periods_integrated}, and the rest of PeriodicOrbit (not the samples).
nlohmann::json orbit_json(const Scene& scene, const PeriodicOrbit& orbit);

} // namespace coulomb2d::orbits
