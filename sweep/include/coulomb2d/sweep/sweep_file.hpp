#pragma once
// A sweep file (docs/sweeps.md): a base scene and axes of scene keys, read from TOML.
// Errors are coulomb2d::SceneError (the file, the key, what is allowed), like a scene file's.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "coulomb2d/scene.hpp"
#include "coulomb2d/scene_file.hpp"

namespace coulomb2d::sweep {

/// What each point computes.
enum class What {
  run,   ///< a full run: the summary fields of `coulomb2d run --json`
  orbit, ///< a periodic orbit: the numbers of `coulomb2d orbit --json` (orbit_fields)
};

/// One axis: scene keys moved together through one list of values.
struct Axis {
  std::vector<std::string> keys; ///< e.g. {"forcing.x.Omega", "forcing.y.Omega"}
  std::vector<double> values;    ///< in sweep order
  std::string scale;             ///< "lin" | "log" (from/to/count) or "list" (values = [...])
};

/// The regime map settings of an optional [map] table (`coulomb2d map`, regime_map.hpp).
struct MapSettings {
  /// Relative bracket width at which the bisection of a cell edge stops: the edge's parameter
  /// is known to `refine` times the axis span (0: no refinement).
  double refine = 1e-9;
  /// Summary fields drawn as heatmaps, besides the regime (what = "orbit": also
  /// spectral_radius and stable, the stability layer).
  std::vector<std::string> fields{"stops_per_period", "stick_fraction", "max_abs_x"};
  /// Cell edges whose regimes differ, refined at most (0: all of them).
  std::size_t max_edges = 0;
};

struct Sweep {
  std::filesystem::path file; ///< the sweep file (messages, default output name)
  std::string title;
  What what = What::run;
  /// The base scene as TOML text, and the name its points are parsed under (the base scene's
  /// file, or the sweep file for an inline [scene] table), so that relative series paths
  /// resolve as in the base scene.
  std::string base_text;
  std::filesystem::path base_name;
  /// Overrides every point is read with, after the axis values (scene_axis of a scene that
  /// carries them, such as the Python module's Scene.with_overrides; a sweep file has none).
  SceneOverrides base_overrides;
  Scene base; ///< the base scene as read (validated)
  std::vector<Axis> axes;
  std::optional<MapSettings> map;

  /// The number of points: the product of the axis lengths.
  std::size_t size() const;
  /// The position of point `index` on each axis. Grid order is row-major: the last axis varies
  /// fastest (nested loops in file order).
  std::vector<std::size_t> position(std::size_t index) const;
  /// The axis values of point `index`.
  std::vector<double> values(std::size_t index) const;
};

/// The largest sweep: more points than this is refused (a typo such as count = 1e9).
inline constexpr std::size_t sweep_max_points = 100'000'000;
/// Sweep files larger than this are refused unread.
inline constexpr std::size_t sweep_max_file_bytes = 1u << 20;

/// Reads a sweep file; `scene = "..."` is relative to it. Throws SceneError.
Sweep read_sweep(const std::filesystem::path& file);
/// The same from TOML text; `name` stands for the file in messages and resolves relative paths.
Sweep parse_sweep(std::string_view toml_text, const std::filesystem::path& name);

/// A one-axis sweep over a scene file, for a program that moves the keys itself (`coulomb2d
/// continue`): the scene file read by the scene reader, `keys` checked as a sweep file's axis
/// keys are (sweepable, each once, not contradicting the scene's structure), with messages that
/// name `flag` (e.g. "--param") and the key. The axis has no values; point_scene(s, {p}) is the
/// scene at p. Throws SceneError.
Sweep scene_axis(const std::filesystem::path& scene_file, const std::vector<std::string>& keys,
                 const std::string& flag);
/// The same from the scene's TOML text (`name` stands for the file in messages and resolves
/// relative paths), read with `overrides` (the Python module's scenes carry them); a key that
/// an override also sets is refused (the override would hide the parameter).
Sweep scene_axis(std::string_view scene_text, const std::filesystem::path& name,
                 const std::vector<std::string>& keys, const std::string& flag,
                 const SceneOverrides& overrides = {});

/// A scene error's message from its key on ("system.mu_k = -1: must be ..."), without the file
/// and position in front: for a message about a point, which names its own place.
std::string message_from_key(const SceneError& e);

/// The keys an axis may name: the numeric scalar keys of a scene file (docs/scene-files.md), with
/// `harmonics[N]` terms, plus `forcing.phase_difference` (phi_y - phi_x: sets forcing.y.phi to
/// forcing.x.phi + value).
const std::vector<std::string>& sweepable_keys();

} // namespace coulomb2d::sweep
