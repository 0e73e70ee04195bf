#pragma once
// The input of `coulomb2d continue SCENE.toml --param KEY[,KEY2] --from A --to B [--step h]
// [--rtol R] [--max-points N]` and of Python's coulomb2d.continue_branch(scene, param=...,
// from_=..., to=..., ...): the keys applied as a sweep applies them (sweep::scene_axis,
// point_scene: the scene reader validates every point), the numbers' ranges, and what the
// orbits need of the scene at both ends (harmonic forcing, a common period, not method moreau).
// One set of rules and messages for the command and the module (docs/continuation.md).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "coulomb2d/continuation/orbit_branch.hpp"
#include "coulomb2d/scene_file.hpp"
#include "coulomb2d/sweep/sweep_file.hpp"

namespace coulomb2d::continuation {

struct ContinueArguments {
  std::vector<std::string> keys; ///< --param: the scene keys moved together
  std::optional<double> from, to;
  std::optional<double> step;  ///< > 0 and <= |to - from| (absent: |to - from| / 50)
  std::optional<double> rtol;  ///< in [1e-14, 1e-6] (absent: the scene's run.rtol)
  long long max_points = 5000; ///< 2 ... 1000000
  /// How messages name an argument: prefix + name, "--rtol" for the command, "rtol" for Python.
  std::string prefix = "--";
  /// The name of the first value without the prefix (Python: "from_", `from` is a keyword).
  std::string from_name = "from";
  /// The name of the point count without the prefix (Python: "max_points").
  std::string max_points_name = "max-points";
};

struct ContinueInput {
  sweep::Sweep axis;             ///< one axis of `keys`, no values: point_scene(axis, {p})
  std::vector<std::string> keys; ///< for branch_json
  OrbitBranchOptions options;    ///< from, to, step, rtol, max_points
  /// The scene at parameter value p: sweep::point_scene(axis, {p}). Throws SceneError.
  Scene scene_at(double p) const;
};

/// Reads the one-axis sweep by `read_axis(keys, flag)` (the command passes sweep::scene_axis of
/// its file, the module scene_axis of the scene's text, name and overrides; flag is
/// prefix + "param"), then checks the arguments and both ends. Throws SceneError naming the
/// scene and the argument: the axis reader's (an unreadable scene, an unknown key with a
/// did-you-mean, a key given twice or one the scene's structure forbids); from/to missing,
/// non-finite or equal; step not in (0, |to - from|]; rtol not in [1e-14, 1e-6]; max_points not
/// in 2 ... 1000000; an end the scene reader refuses (its message from the key on); forcing
/// that is a time series; no common period of the forcing; run.method "moreau" with the exact
/// law.
ContinueInput continue_input(const std::function<sweep::Sweep(const std::vector<std::string>& keys,
                                                              const std::string& flag)>& read_axis,
                             const ContinueArguments& arguments);

/// "forcing.x.Omega,forcing.y.Omega" -> {"forcing.x.Omega", "forcing.y.Omega"} (an empty text
/// gives one empty key, which the axis reader refuses).
std::vector<std::string> split_keys(const std::string& text);

} // namespace coulomb2d::continuation
