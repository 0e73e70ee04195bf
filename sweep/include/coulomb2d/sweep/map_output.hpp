#pragma once
// The files of a regime map in a folder:
//   grid.csv, grid.jsonl  the grid's rows (the format of a sweep's output);
//   boundary.csv          the refined boundary points (edge, bracket, regimes on each side);
//   map.dat               gnuplot data: index 0 the grid cells (x y regime x_lo x_hi y_lo y_hi
//                         then the [map] fields), index 1 the boundary points (x y regime_lo
//                         regime_hi), then the caller's extra blocks;
//   map.gp                the gnuplot script of the heatmaps (map.png, map.svg): the regime with
//                         its boundary points, then one panel per [map] field; the caller runs
//                         `gnuplot map.gp` in the folder (outputs::run_program: no shell);
//   map.json              what was computed: axes, regimes counted, boundary points, runs.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "coulomb2d/sweep/regime_map.hpp"

namespace coulomb2d::sweep {

/// What a caller (a reproduction) adds to the figure.
struct MapExtras {
  std::string title;      ///< the figure's title (default: the sweep's title)
  std::string dat_blocks; ///< more gnuplot data blocks appended to map.dat (index 2, 3, ...)
  /// Plot clauses appended to the regime panel's `plot` command, e.g.
  /// `, 'map.dat' index 2 u 1:2 w l lw 2 t 'closed form'`.
  std::string regime_plot;
};

/// Writes the files (the folder must exist). Returns map.json's content. Throws
/// std::runtime_error when a file cannot be written.
nlohmann::json write_map(const Sweep&, const MapSettings&, const RegimeMap&,
                         const std::filesystem::path& folder, const MapExtras&);

} // namespace coulomb2d::sweep
