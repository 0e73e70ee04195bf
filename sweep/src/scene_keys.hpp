#pragma once
// Scene keys on a parsed scene table (toml++ stays inside the sweep library): which keys a sweep
// may move, setting one, and the conflicts with the base scene's structure that no value can
// fix. The values themselves are checked by the scene reader, point by point.
#include <toml++/toml.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace coulomb2d::sweep::detail {

/// The pseudo key for phi_y - phi_x.
inline constexpr std::string_view phase_difference_key = "forcing.phase_difference";

/// True for a key of sweepable_keys() or a harmonics term key `forcing.x.harmonics[3].Omega`.
bool is_sweepable(std::string_view key);

/// Sets a scene key in a scene table, creating the tables on its path. The phase difference is
/// not set here (apply_point does it last).
void set_key(toml::table& scene, std::string_view key, double value);

/// Sets every axis key of a point: `keys[a]` to `values[a]`; the phase difference last, as
/// forcing.y.phi = forcing.x.phi + value (forcing.x.phi of the point, 0 when absent).
void apply_point(toml::table& scene, const std::vector<std::vector<std::string>>& keys,
                 const std::vector<double>& values);

/// Why a key cannot be swept over this base scene (whatever its values), or nullopt.
/// `all_keys` are every key of the sweep (some conflicts need two keys swept together).
std::optional<std::string> structure_problem(const toml::table& base, std::string_view key,
                                             const std::vector<std::string>& all_keys);

} // namespace coulomb2d::sweep::detail
