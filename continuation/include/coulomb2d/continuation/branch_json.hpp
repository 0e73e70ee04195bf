#pragma once
// The JSON of `coulomb2d continue --json` (keys: docs/continuation.md, "The output").
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "coulomb2d/continuation/orbit_branch.hpp"

namespace coulomb2d::continuation {

/// {status ("complete" | "failed"), complete, message, model, line, param [keys], from, to,
///  points [{param, max_abs_x, max_abs_y, max_radius, phase, stops_per_period, stick_fraction,
///  dissipation_per_period, slip_path_length, energy_residual, ..., multipliers [{re, im, abs}],
///  spectral_radius, stable, ...}], special_points [{kind, param, bracket, resolved, ...}], stats}.
/// Non-finite numbers are null.
nlohmann::json branch_json(const OrbitBranch&, const std::vector<std::string>& keys, double from,
                           double to);

} // namespace coulomb2d::continuation
