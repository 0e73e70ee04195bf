#pragma once
// Reading scenes from TOML files (format, keys, defaults and rules: docs/scene-files.md).
#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "coulomb2d/scene.hpp"

namespace coulomb2d {

/// Bad input: the message names the file, the key and what is allowed.
/// what() reads `FILE[:LINE:COLUMN]: KEY ...: ...`, e.g.
/// `scene.toml:12:9: run.alpha = -5: must be a finite number > 0 and <= 1e12`.
/// key() is the full dotted TOML key (`forcing.x.beta`, `forcing.y.harmonics[1].Omega`), or
/// `(syntax)` for malformed TOML and `(file)` for a file that cannot be read.
class SceneError : public std::runtime_error {
public:
  SceneError(std::string file, std::string key, const std::string& message,
             std::string allowed = {})
      : std::runtime_error(message), file_(std::move(file)), key_(std::move(key)),
        allowed_(std::move(allowed)) {}
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  /// What the key allows, e.g. "a finite number > 0 and <= 1e12" (empty when not applicable).
  const std::string& allowed() const { return allowed_; }

private:
  std::string file_;
  std::string key_;
  std::string allowed_;
};

/// Limits against runs that would overflow: parameter magnitudes (|beta|, |x0|, Omega, alpha,
/// ...) and the run length in time units (run.duration, or run.periods times the period).
inline constexpr double scene_max_magnitude = 1e12;
inline constexpr double scene_max_run_time = 1e9;
/// Scene files larger than this are refused unread (a scene is a few hundred bytes).
inline constexpr std::size_t scene_max_file_bytes = 1u << 20;
/// Key segments plus array levels (`forcing.x.harmonics[0].beta` is 5): deeper text is refused
/// before it is parsed (the TOML library recurses once per level).
inline constexpr int scene_max_depth = 16;

/// Reads and validates a scene file. Throws SceneError on any bad input.
Scene read_scene(const std::filesystem::path& file);
/// The same from TOML text; `name` stands for the file in messages and resolves relative paths.
Scene parse_scene(std::string_view toml_text, const std::filesystem::path& name);
/// Checks a scene built in code (the same rules as for files). Throws SceneError.
void validate_scene(const Scene&);

/// The optimal-string-alignment edit distance (insertions, deletions, substitutions and
/// transpositions of adjacent characters), ignoring ASCII case.
int edit_distance(std::string_view a, std::string_view b);
/// The candidate closest to `word` within `max_distance` edits (the first one on ties), for
/// "did you mean" hints; nullopt when none is that close.
std::optional<std::string> closest_match(std::string_view word,
                                         const std::vector<std::string>& candidates,
                                         int max_distance = 2);

} // namespace coulomb2d
