#pragma once
// The machine-readable summary of a run (JSON) and the trajectory (CSV).
#include <filesystem>
#include <nlohmann/json.hpp>

#include "coulomb2d/analysis.hpp"

namespace coulomb2d {

/// The summary printed by `coulomb2d run --json` (keys: README, "The run summary"). With
/// `detailed`, it also lists the stick intervals and the events (summary.json of --out).
nlohmann::json summary_json(const Scene&, const Solution&, const Analysis&, bool detailed);

/// CSV with header t,x,y,vx,vy,F_mu_x,F_mu_y,theta,mode (mode: 0 slip, 1 stick); full precision.
void write_trajectory_csv(const std::filesystem::path& file, const Solution&);

} // namespace coulomb2d
