#pragma once
// The rows of a sweep's output: the columns, and one point's CSV and JSON lines. Both carry the
// same fields in the same order, numbers at round-trip precision (the shortest text that reads
// back to the same double), so that a row is the same bytes whatever computed it.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "coulomb2d/sweep/sweep_file.hpp"

namespace coulomb2d::sweep {

/// The summary fields of `coulomb2d run --json` that are numbers or booleans, under their JSON
/// names; nested objects flattened with a dot (`orbit_shape.extent`, `stats.steps`). Left out:
/// strings (title, scene, model, method, solver, orbit), arrays (window, final_state) and the
/// settings (inputs, not results).
const std::vector<std::string>& summary_fields();

/// The numbers and booleans of `coulomb2d orbit --json` (orbit_json), flattened the same way:
/// the fields of a `what = "orbit"` point.
const std::vector<std::string>& orbit_fields();
/// summary_fields() or orbit_fields().
const std::vector<std::string>& point_fields(What);

/// index, i0 ... i<k-1> (the position on each axis), every axis key, status, message, then the
/// point fields (point_fields(sweep.what)).
std::vector<std::string> columns(const Sweep&);
/// The CSV header line (without the newline).
std::string csv_header(const Sweep&);

/// One point's output: its CSV line and its JSON line, without the newlines.
struct Row {
  std::size_t index = 0;
  std::string csv;
  std::string json;
};

/// The text every row of point `index` begins with: `index,i0,...,values...,` in CSV and
/// `{"index":...,"i0":...,...,"forcing.x.Omega":...,` in JSON (resume checks it).
std::string csv_identity(const Sweep&, std::size_t index);
std::string json_identity(const Sweep&, std::size_t index);

/// The row of a point: its status ("finished", a solver status, "invalid" for a scene the scene
/// reader refuses, "error" for an exception), a message, and the summary (null fields when
/// there is none).
Row make_row(const Sweep&, std::size_t index, std::string_view status, std::string_view message,
             const nlohmann::json* summary);

/// The shortest round-trip text of a finite double (std::to_chars).
std::string number_text(double);
/// A field as CSV writes it: quoted when it holds a comma, a quote or a line break.
std::string csv_field(std::string_view);

/// A summary field by its flattened name: null when absent or not a number/boolean.
const nlohmann::json& summary_field(const nlohmann::json& summary, const std::string& name);

} // namespace coulomb2d::sweep
