#pragma once
// The machine-readable summary of a run (JSON) and the trajectory (CSV).
#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "coulomb2d/analysis.hpp"

namespace coulomb2d {

/// The summary printed by `coulomb2d run --json` (keys: docs/outputs.md). With `detailed`, it
/// also lists the stick intervals and the events (summary.json of --out). Every string in it is
/// valid UTF-8 (valid_utf8); `replaced_invalid_utf8` lists the keys whose text had to be changed.
/// A run that did not finish has null statistics (analysis.hpp, WindowKind::none).
nlohmann::json summary_json(const Scene&, const Solution&, const Analysis&, bool detailed);

/// Where `coulomb2d run` (without --out), a sweep's run point and Python's coulomb2d.run() start
/// recording (SolveOptions::record_from): the last two statistics periods, the one the summary
/// analyses and the one before it for the periodic residual (the whole run without a period).
/// One rule for all of them, so that they give the same summary to the last bit.
inline double summary_record_from(const Scene& scene) {
  const double T = statistics_period(scene).value_or(run_duration(scene));
  return std::max(0.0, run_duration(scene) - 2.0 * T);
}

/// `text` with every byte that is not part of a valid UTF-8 sequence replaced by U+FFFD (JSON holds
/// only UTF-8; nlohmann::json throws on anything else). `replaced`, when given, is set to true when
/// a byte was replaced (and left alone otherwise).
std::string valid_utf8(std::string_view text, bool* replaced = nullptr);

/// CSV with header t,x,y,vx,vy,F_mu_x,F_mu_y,theta,mode (mode: 0 slip, 1 stick); full precision.
void write_trajectory_csv(const std::filesystem::path& file, const Solution&);

} // namespace coulomb2d
