#pragma once
// The input of `coulomb2d orbit SCENE.toml [--model --method --alpha --rtol --multiple
// --no-transverse]` and of
// Python's coulomb2d.orbit(scene, model=..., ...): the scene with the arguments as overrides, read
// and validated once by the scene reader (scene_file.hpp, SceneOverride), then what the orbit
// solver needs besides a valid scene. One set of rules and messages for the command and the
// module (docs/orbits.md, "The command").
#include <functional>
#include <map>
#include <optional>
#include <string>

#include "coulomb2d/orbits/periodic_orbit.hpp"
#include "coulomb2d/scene_file.hpp"

namespace coulomb2d::orbits {

struct OrbitArguments {
  std::optional<std::string> model;  ///< run.model: xia | xia-isotropic | exact (not moreau)
  std::optional<std::string> method; ///< run.method: the marching run that starts Newton
  std::optional<double> alpha;       ///< run.alpha
  /// run.rtol and OrbitOptions::rtol (then atol = rtol / 100): at most 1e-3
  std::optional<double> rtol;
  long long multiple = 1; ///< k: the orbit's period is k statistics periods, 1 ... 1000
  /// A line orbit's sideways probes (OrbitOptions::transverse_sizes); false (--no-transverse):
  /// the in-line orbit only, its verdict `stable` the in-line one (what a 1-D scene asks).
  bool transverse = true;
  /// How messages name an argument: prefix + name, "--rtol" for the command, "rtol" for Python.
  std::string prefix = "--";
  /// Numbers as typed, by name without the prefix ("rtol"), for messages (absent: as printed).
  std::map<std::string, std::string> typed;
};

struct OrbitInput {
  Scene scene;
  OrbitOptions options;
};

/// Reads the scene by `read` with the arguments as overrides (the command passes
/// read_scene(file, o), the module parse_scene(text, name, o)) and makes the orbit options.
/// Throws SceneError: the reader's (a bad file, key or override, naming the argument), and,
/// naming the argument or key: model "moreau" (the period map runs the exact law itself; the
/// marching run may use method "moreau"), rtol above 1e-3, multiple outside 1 ... 1000, forcing
/// that is a time series (forcing.x.series), no common period of the forcing (run.period).
OrbitInput orbit_input(const std::function<Scene(const SceneOverrides&)>& read,
                       const OrbitArguments& arguments);

} // namespace coulomb2d::orbits
