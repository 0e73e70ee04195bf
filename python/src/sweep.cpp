// coulomb2d._core: sweeps (coulomb2d::sweep, issue 16): a sweep file read by the sweep reader,
// its rows computed on threads without the GIL by the function `coulomb2d sweep` runs for each
// point (evaluate_row), as the CSV and JSON lines the command writes; regime maps (compute_map,
// `coulomb2d map`).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <stdexcept>
#include <vector>

#include "convert.hpp"
#include "coulomb2d/sweep/point.hpp"
#include "coulomb2d/sweep/regime_map.hpp"
#include "coulomb2d/sweep/rows.hpp"
#include "coulomb2d/sweep/runner.hpp"
#include "coulomb2d/sweep/sweep_file.hpp"

namespace coulomb2d::python {

namespace {

unsigned thread_count(std::optional<long long> threads) {
  if (!threads) return 0; // all cores
  if (*threads < 1 || *threads > 4096)
    throw std::invalid_argument("threads = " + std::to_string(*threads) +
                                ": must be an integer 1 ... 4096 (None: all cores)");
  return static_cast<unsigned>(*threads);
}

// The rows of the points in grid order: (CSV line, JSON line) as `coulomb2d sweep` writes them.
std::vector<sweep::Row> rows(const sweep::Sweep& s, unsigned threads) {
  std::vector<sweep::Row> out(s.size());
  std::vector<std::size_t> todo(s.size());
  for (std::size_t i = 0; i < todo.size(); ++i) todo[i] = i;
  py::gil_scoped_release nogil;
  // Each index is computed once, by one thread: the rows are written to distinct elements.
  sweep::run_points(
      todo, threads, [&](std::size_t i) { return sweep::evaluate_row(s, i); },
      [&](const sweep::Row& r) { out[r.index] = r; });
  return out;
}

py::list row_lines(const std::vector<sweep::Row>& rows) {
  py::list l;
  for (const sweep::Row& r : rows) l.append(py::make_tuple(text(r.csv), text(r.json)));
  return l;
}

py::dict boundary_point(const sweep::BoundaryPoint& p) {
  py::dict d;
  d["axis"] = p.axis;
  d["a"] = p.a;
  d["b"] = p.b;
  d["x"] = p.x();
  d["y"] = p.y();
  d["lo"] = p.lo;
  d["hi"] = p.hi;
  d["regime_lo"] = p.regime_lo;
  d["regime_hi"] = p.regime_hi;
  d["regime_lo_name"] = sweep::regime_name(p.regime_lo);
  d["regime_hi_name"] = sweep::regime_name(p.regime_hi);
  d["evaluations"] = p.evaluations;
  d["third_regime"] = p.third_regime;
  d["unresolved"] = p.unresolved;
  d["why"] = text(p.why);
  return d;
}

} // namespace

void bind_sweep(py::module_& m) {
  py::class_<sweep::Sweep>(m, "Sweep", "A sweep read by the reader of `coulomb2d sweep`")
      .def_static(
          "_read", [](const py::bytes& path) { return sweep::read_sweep(std::string(path)); },
          py::arg("path"))
      .def_static(
          "_parse",
          [](const std::string& toml_text, const py::bytes& name) {
            return sweep::parse_sweep(toml_text, std::string(name));
          },
          py::arg("toml_text"), py::arg("name"))
      .def_property_readonly("file", [](const sweep::Sweep& s) { return file_name(s.file); })
      .def_property_readonly("title", [](const sweep::Sweep& s) { return text(s.title); })
      .def_property_readonly(
          "what",
          [](const sweep::Sweep& s) { return s.what == sweep::What::run ? "run" : "orbit"; })
      .def_property_readonly("size", &sweep::Sweep::size, "The number of points")
      .def_property_readonly(
          "axes",
          [](const sweep::Sweep& s) {
            py::list l;
            for (const sweep::Axis& a : s.axes) {
              py::dict d;
              d["keys"] = a.keys;
              d["values"] =
                  py::array_t<double>(static_cast<py::ssize_t>(a.values.size()), a.values.data());
              d["scale"] = a.scale;
              l.append(d);
            }
            return l;
          },
          "The axes: keys, values (float64), scale")
      .def_property_readonly(
          "columns", [](const sweep::Sweep& s) { return sweep::columns(s); },
          "The fields of a row, in the order of the CSV header")
      .def_property_readonly("csv_header",
                             [](const sweep::Sweep& s) { return sweep::csv_header(s); })
      .def("__repr__", [](const sweep::Sweep& s) {
        return text("<coulomb2d.Sweep " + s.file.string() + ": " + std::to_string(s.size()) +
                    " points>");
      });

  m.def(
      "_sweep_rows",
      [](const sweep::Sweep& s, std::optional<long long> threads) {
        return row_lines(rows(s, thread_count(threads)));
      },
      py::arg("sweep"), py::arg("threads") = py::none(),
      "The rows of every point in grid order, (CSV line, JSON line) as `coulomb2d sweep` writes "
      "them; computed on `threads` threads (None: all cores) without the GIL");

  m.def(
      "_regime_map",
      [](const sweep::Sweep& s, std::optional<long long> threads) {
        const unsigned n = thread_count(threads);
        const sweep::MapSettings settings = s.map.value_or(sweep::MapSettings{});
        sweep::RegimeMap map;
        {
          py::gil_scoped_release nogil;
          map = sweep::compute_map(s, settings, n, false);
        }
        std::vector<sweep::Row> grid;
        for (std::size_t i = 0; i < map.grid.size(); ++i) {
          const sweep::PointResult& r = map.grid[i];
          grid.push_back(
              sweep::make_row(s, i, r.status, r.message, r.summary ? &*r.summary : nullptr));
        }
        py::dict d;
        d["rows"] = row_lines(grid);
        d["regimes"] = map.regimes;
        py::list boundary;
        for (const sweep::BoundaryPoint& p : map.boundary) boundary.append(boundary_point(p));
        d["boundary"] = boundary;
        d["refinement_runs"] = map.refinement_runs;
        d["refine"] = settings.refine;
        d["fields"] = settings.fields;
        return d;
      },
      py::arg("sweep"), py::arg("threads") = py::none(),
      "compute_map of `coulomb2d map` with the sweep's [map] settings, without the GIL");

  m.def("_regime_name", &sweep::regime_name, py::arg("regime"));
}

} // namespace coulomb2d::python
