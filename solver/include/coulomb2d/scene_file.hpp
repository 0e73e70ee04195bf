#pragma once
// Reading scenes from TOML files (format, keys, defaults and rules: docs/scene-files.md).
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "coulomb2d/scene.hpp"

namespace coulomb2d {

// SceneError and validate_scene() are declared in scene.hpp.

/// Limits against runs that would overflow: parameter magnitudes (|beta|, |x0|, Omega, alpha,
/// ...) and the run length in time units (run.duration, or run.periods times the period).
inline constexpr double scene_max_magnitude = 1e12;
inline constexpr double scene_max_run_time = 1e9;
/// Scene files larger than this are refused unread (a scene is a few hundred bytes).
inline constexpr std::size_t scene_max_file_bytes = 1u << 20;
/// Key segments plus array levels (`forcing.x.harmonics[0].beta` is 5): deeper text is refused
/// before it is parsed (the TOML library recurses once per level).
inline constexpr int scene_max_depth = 16;

/// A value that replaces (or adds) one key of a scene file, e.g. from a command-line flag or a
/// keyword argument. The scene reader puts it into the TOML document before it reads the
/// structure, so the file's values and the overrides obey the same rules and are validated
/// together, once; a message about the key names the override first, with its value as typed:
/// `scene.toml: --duration = 5e9 (run.duration): must be a finite number > 0 and <= 1e9`.
/// An override of run.model that changes the model drops the file's run.method (chosen for the
/// file's model) unless run.method is overridden too.
struct SceneOverride {
  std::string key; ///< a dotted TOML key of tables: "run.duration", "forcing.x.beta"
  std::variant<double, long long, bool, std::string> value;
  std::string origin;     ///< what set it, as messages name it: "--duration"
  std::string typed = {}; ///< the value as typed, for messages (empty: as printed)
};
using SceneOverrides = std::vector<SceneOverride>;

/// Reads a scene file, applies the overrides, validates. Throws SceneError on any bad input.
/// The same as parse_scene(read_scene_text(file), file, overrides).
Scene read_scene(const std::filesystem::path& file, const SceneOverrides& overrides = {});
/// The text of a scene file, read as read_scene reads it (throws its SceneError, key "(file)",
/// for a file that cannot be read or is larger than scene_max_file_bytes). For a caller that
/// keeps the text to apply other overrides later (the Python module's Scene.with_overrides).
std::string read_scene_text(const std::filesystem::path& file);
/// The same from TOML text; `name` stands for the file in messages and resolves relative paths.
Scene parse_scene(std::string_view toml_text, const std::filesystem::path& name,
                  const SceneOverrides& overrides = {});

/// The optimal-string-alignment edit distance (insertions, deletions, substitutions and
/// transpositions of adjacent characters), ignoring ASCII case.
int edit_distance(std::string_view a, std::string_view b);
/// The candidate closest to `word` within `max_distance` edits (the first one on ties), for
/// "did you mean" hints; nullopt when none is that close.
std::optional<std::string> closest_match(std::string_view word,
                                         const std::vector<std::string>& candidates,
                                         int max_distance = 2);

} // namespace coulomb2d
