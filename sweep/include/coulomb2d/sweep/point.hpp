#pragma once
// One point of a sweep: its scene (the base scene with the axis values, read by the scene
// reader, so that every point obeys the rules and messages of a scene file) and its run.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "coulomb2d/scene.hpp"
#include "coulomb2d/sweep/rows.hpp"
#include "coulomb2d/sweep/sweep_file.hpp"

namespace coulomb2d::sweep {

/// The base scene with axis a's keys set to axis_values[a]. Throws coulomb2d::SceneError when
/// the scene reader refuses the result.
Scene point_scene(const Sweep&, const std::vector<double>& axis_values);

/// What a point gave: its status, a message, and the summary of `coulomb2d run --json`
/// (summary_json of the run and its analysis) when there is one.
struct PointResult {
  std::string status;  ///< "finished", a solver or orbit status, "invalid" or "error"
  std::string message; ///< why, when status is not "finished"
  std::optional<nlohmann::json> summary;
};

/// Runs a scene as `coulomb2d run SCENE --json` does (the same recording window, the same
/// summary). Never throws: an exception becomes status "error".
PointResult run_point(const Scene&);

/// The periodic orbit of a scene as `coulomb2d orbit SCENE --json` computes it (the orbit
/// solver's defaults), its summary orbit_json. Status "finished" when Newton converged, else the
/// orbit's status ("not_converged", "failed") with its message: an orbit that did not converge is
/// a failed point, never a row of numbers that look like an orbit (its fields are still the
/// last iterate's, under that status). Never throws.
PointResult orbit_point(const Scene&);

/// point_scene + run_point (orbit_point for what = "orbit") at the given axis values ("invalid"
/// when the reader refuses them).
PointResult evaluate(const Sweep&, const std::vector<double>& axis_values);

/// The row of grid point `index`.
Row evaluate_row(const Sweep&, std::size_t index);

} // namespace coulomb2d::sweep
