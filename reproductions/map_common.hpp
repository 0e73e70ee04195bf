#pragma once
// What the regime-map reproductions (map_denhartog, map_elliptic) share: a map computed from a
// sweep file written into the output folder (so that `coulomb2d map <that file>` reruns it), its
// figure recorded, and the refined boundary points between two groups of regimes.
#include <functional>
#include <string>
#include <vector>

#include "coulomb2d/sweep/map_output.hpp"
#include "coulomb2d/sweep/regime_map.hpp"
#include "repro.hpp"

namespace coulomb2d::repro {

struct MapRun {
  sweep::Sweep sweep;
  sweep::MapSettings settings;
  sweep::RegimeMap map;
  json summary;         ///< map.json
  std::string folder;   ///< relative to the output folder
  double seconds = 0.0; ///< wall time of the grid and the refinement
};

/// Writes `sweep_text` into <out>/<name>.toml, computes the map on all cores, writes its files
/// into <out>/<name>/ and records the figure (map.png / map.svg) with `caption`.
MapRun run_map(Results&, const std::string& name, const std::string& sweep_text,
               const sweep::MapExtras&, const std::string& caption);

/// The refined boundary points with one side's regime in `one` and the other's in `other`.
std::vector<sweep::BoundaryPoint> boundary_between(const sweep::RegimeMap&,
                                                   const std::function<bool(int)>& one,
                                                   const std::function<bool(int)>& other);

/// The regimes present in the grid, as "non-stop 120, 2 stops 80, rest 30".
std::string regime_counts(const sweep::RegimeMap&);

/// A root of f on [a, b] where f(a) and f(b) differ in sign, by bisection to one ulp; NaN when
/// they do not.
double bisect_root(const std::function<double(double)>& f, double a, double b);

} // namespace coulomb2d::repro
