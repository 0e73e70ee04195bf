// coulomb2d._core: run() (the summary of `coulomb2d run --json`), solve() (a Run with the
// trajectory as numpy arrays, at the solver's steps or on a uniform grid of the dense output,
// its events and stick intervals) and the C++ timing of the overhead benchmark.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <stdexcept>

#include "convert.hpp"
#include "coulomb2d/analysis.hpp"
#include "coulomb2d/input_force.hpp"
#include "coulomb2d/output.hpp"
#include "coulomb2d/run_budget.hpp"
#include "coulomb2d/solve.hpp"
#include "coulomb2d/trajectory.hpp"

namespace coulomb2d::python {

namespace {

using Array = py::array_t<double>;

/// What `coulomb2d run` stores without --out: the same record_from gives the same steps.
SolveOptions summary_options(const Scene& scene) {
  SolveOptions options;
  options.record_from = summary_record_from(scene); // output.hpp: the command's rule
  return options;
}

/// A run past the limits of run_budget.hpp is refused before it starts, as `coulomb2d run`
/// refuses it (docs/run.md): ValueError with the numbers and the keys to change.
void check_budget(const Scene& scene, double record_from) {
  if (const auto why = check_run_budget(scene, {record_from, false, std::nullopt}))
    throw std::invalid_argument(
        (scene.source.empty() ? std::string("<scene>") : scene.source.string()) + ": " + *why);
}

/// The summary of `coulomb2d run --json`, computed without the GIL.
nlohmann::json run_summary(const Scene& scene) {
  check_budget(scene, summary_record_from(scene));
  py::gil_scoped_release nogil;
  const Solution sol = solve(scene, summary_options(scene));
  return summary_json(scene, sol, analyse(scene, sol), false);
}

struct Run {
  SceneDoc doc; // the scene and what it was read from
  Solution sol;
  Analysis an;
};

// A 1-D float64 array of n values f(i).
template <class F> Array column(std::size_t n, F f) {
  Array a(static_cast<py::ssize_t>(n));
  auto w = a.mutable_unchecked<1>();
  for (std::size_t i = 0; i < n; ++i) w(static_cast<py::ssize_t>(i)) = f(i);
  return a;
}

} // namespace

void put_state_columns(py::dict& d, const std::vector<Sample>& s) {
  const std::size_t n = s.size();
  d["t"] = column(n, [&](std::size_t i) { return s[i].t; });
  d["x"] = column(n, [&](std::size_t i) { return s[i].state[ix]; });
  d["y"] = column(n, [&](std::size_t i) { return s[i].state[iy]; });
  d["vx"] = column(n, [&](std::size_t i) { return s[i].state[ivx]; });
  d["vy"] = column(n, [&](std::size_t i) { return s[i].state[ivy]; });
}

py::object mode_column(const std::vector<Sample>& s) {
  py::array_t<std::int8_t> mode(static_cast<py::ssize_t>(s.size()));
  auto md = mode.mutable_unchecked<1>();
  for (std::size_t i = 0; i < s.size(); ++i)
    md(static_cast<py::ssize_t>(i)) = static_cast<std::int8_t>(s[i].mode);
  return mode;
}

namespace {

py::dict steps(const Run& r) {
  const auto& s = r.sol.samples;
  const std::size_t n = s.size();
  py::dict d;
  put_state_columns(d, s);
  Array friction({static_cast<py::ssize_t>(n), py::ssize_t{2}});
  auto f = friction.mutable_unchecked<2>();
  for (std::size_t i = 0; i < n; ++i) {
    f(static_cast<py::ssize_t>(i), 0) = s[i].friction.x;
    f(static_cast<py::ssize_t>(i), 1) = s[i].friction.y;
  }
  d["friction"] = friction;
  d["theta"] = column(n, [&](std::size_t i) { return s[i].theta; });
  d["mode"] = mode_column(s);
  return d;
}

// The uniform grid t_k = begin + k dt, k = 0 ... n, t_n <= end: the dense output
// (trajectory.hpp: quintic Hermite per interval, never across a switch; at a switch time the
// interval after it). The friction is F_in - x'' of the interpolant (Eqs. 10-11, 23), the mode
// that of the interval's first sample.
py::dict resampled(const Run& r, double dt, std::optional<double> begin_opt,
                   std::optional<double> end_opt) {
  const Solution& sol = r.sol;
  if (sol.samples.size() < 2) throw std::invalid_argument("the run recorded fewer than 2 samples");
  const double t_first = sol.samples.front().t, t_last = sol.samples.back().t;
  const double begin = begin_opt.value_or(t_first), end = end_opt.value_or(t_last);
  if (!(std::isfinite(dt) && dt > 0.0))
    throw std::invalid_argument("sample_dt = " + std::to_string(dt) +
                                ": must be a finite number > 0");
  if (!(begin >= t_first && end <= t_last && begin <= end))
    throw std::invalid_argument("begin/end must satisfy t_begin <= begin <= end <= t_end (the "
                                "recorded range [" +
                                std::to_string(t_first) + ", " + std::to_string(t_last) +
                                "]; see solve(record_from=...))");
  const double count = std::floor((end - begin) / dt);
  if (count > 1e8) throw std::invalid_argument("more than 1e8 grid points: raise sample_dt");
  std::size_t n = static_cast<std::size_t>(count) + 1;
  while (n > 1 && begin + static_cast<double>(n - 1) * dt > end) --n; // round-off of the floor
  if (begin + static_cast<double>(n) * dt <= end) ++n;

  Array t(static_cast<py::ssize_t>(n)), x(static_cast<py::ssize_t>(n)),
      y(static_cast<py::ssize_t>(n)), vx(static_cast<py::ssize_t>(n)),
      vy(static_cast<py::ssize_t>(n));
  Array friction({static_cast<py::ssize_t>(n), py::ssize_t{2}});
  py::array_t<std::int8_t> mode(static_cast<py::ssize_t>(n));
  auto wt = t.mutable_unchecked<1>();
  auto wx = x.mutable_unchecked<1>();
  auto wy = y.mutable_unchecked<1>();
  auto wvx = vx.mutable_unchecked<1>();
  auto wvy = vy.mutable_unchecked<1>();
  auto wf = friction.mutable_unchecked<2>();
  auto wm = mode.mutable_unchecked<1>();
  {
    py::gil_scoped_release nogil;
    for (std::size_t k = 0; k < n; ++k) {
      const auto i = static_cast<py::ssize_t>(k);
      const double tk = begin + static_cast<double>(k) * dt;
      const std::size_t j = interval_index(sol, tk);
      const Sample& a = sol.samples[j];
      const Sample& b = sol.samples[std::min(j + 1, sol.samples.size() - 1)];
      const State q = b.t > a.t ? interpolate_in(a, b, tk) : a.state;
      const Vec2 acc = b.t > a.t ? acceleration_in(a, b, tk) : a.accel;
      const Vec2 F_in =
          input_force(r.doc.scene.system, r.doc.scene.forcing.value(tk), position(q), velocity(q));
      wt(i) = tk;
      wx(i) = q[ix];
      wy(i) = q[iy];
      wvx(i) = q[ivx];
      wvy(i) = q[ivy];
      wf(i, 0) = F_in.x - acc.x;
      wf(i, 1) = F_in.y - acc.y;
      wm(i) = static_cast<std::int8_t>(a.mode);
    }
  }
  py::dict d;
  d["t"] = t;
  d["x"] = x;
  d["y"] = y;
  d["vx"] = vx;
  d["vy"] = vy;
  d["friction"] = friction;
  d["mode"] = mode;
  return d;
}

py::dict events(const Run& r) {
  const auto& e = r.sol.events;
  py::list kinds;
  for (const Event& ev : e) kinds.append(std::string(to_string(ev.kind)));
  py::dict d;
  d["t"] = column(e.size(), [&](std::size_t i) { return e[i].t; });
  d["kind"] = kinds;
  d["x"] = column(e.size(), [&](std::size_t i) { return e[i].position.x; });
  d["y"] = column(e.size(), [&](std::size_t i) { return e[i].position.y; });
  return d;
}

py::dict intervals(const std::vector<StickInterval>& s) {
  py::dict d;
  d["begin"] = column(s.size(), [&](std::size_t i) { return s[i].begin; });
  d["end"] = column(s.size(), [&](std::size_t i) { return s[i].end; });
  d["x"] = column(s.size(), [&](std::size_t i) { return s[i].position.x; });
  d["y"] = column(s.size(), [&](std::size_t i) { return s[i].position.y; });
  return d;
}

} // namespace

void bind_solve(py::module_& m) {
  m.def(
      "_run", [](const SceneDoc& d) { return to_python(run_summary(d.scene)); }, py::arg("scene"),
      "The summary of `coulomb2d run --json` (the same record range, the same numbers)");

  m.def(
      "_solve",
      [](const SceneDoc& d, double record_from) {
        check_budget(d.scene, record_from);
        auto r = std::make_unique<Run>();
        r->doc = d;
        {
          py::gil_scoped_release nogil;
          SolveOptions options;
          options.record_from = record_from;
          r->sol = solve(r->doc.scene, options);
          r->an = analyse(r->doc.scene, r->sol);
        }
        return r;
      },
      py::arg("scene"), py::arg("record_from"));

  py::class_<Run>(m, "Run", "A solved scene: its summary, trajectory, events and stick intervals")
      .def_property_readonly("scene", [](const Run& r) { return r.doc; })
      .def_property_readonly("solver", [](const Run& r) { return r.sol.solver; })
      .def_property_readonly("status",
                             [](const Run& r) { return std::string(to_string(r.sol.status)); })
      .def_property_readonly("message", [](const Run& r) { return text(r.sol.message); })
      .def_property_readonly("ok", [](const Run& r) { return r.sol.ok(); })
      .def_property_readonly("t_begin", [](const Run& r) { return r.sol.t_begin; })
      .def_property_readonly("t_end", [](const Run& r) { return r.sol.t_end; })
      .def(
          "summary",
          [](const Run& r, bool detailed) {
            return to_python(summary_json(r.doc.scene, r.sol, r.an, detailed));
          },
          py::arg("detailed") = false)
      .def("steps", &steps)
      .def("resampled", &resampled, py::arg("dt"), py::arg("begin") = py::none(),
           py::arg("end") = py::none())
      .def("events", &events)
      .def("stick_intervals", [](const Run& r) { return intervals(r.sol.stick_intervals); })
      .def("window_stick_intervals", [](const Run& r) { return intervals(r.an.stick_intervals); })
      .def(
          "state",
          [](const Run& r, double t) {
            if (r.sol.samples.empty() ||
                !(t >= r.sol.samples.front().t && t <= r.sol.samples.back().t))
              throw std::invalid_argument("t = " + std::to_string(t) +
                                          " is outside the recorded range");
            const State q = interpolate(r.sol, t);
            return py::make_tuple(q[0], q[1], q[2], q[3]);
          },
          py::arg("t"));

  // The C++ side of bench/python_overhead.py: `repeats` runs of exactly what _run does without
  // Python (no argument or result conversion), each timed by the thread's CPU clock (the clock
  // of Python's time.thread_time()), in seconds: on a shared machine the wall clock would also
  // count other processes' time slices.
  m.def(
      "_time_run_cpp",
      [](const SceneDoc& d, int repeats) {
        const Scene& scene = d.scene;
        const auto cpu = [] {
          timespec ts{};
          clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
          return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
        };
        std::vector<double> seconds;
        py::gil_scoped_release nogil;
        for (int k = 0; k < repeats; ++k) {
          const double t0 = cpu();
          const Solution sol = solve(scene, summary_options(scene));
          const nlohmann::json j = summary_json(scene, sol, analyse(scene, sol), false);
          const double t1 = cpu();
          if (j.is_null()) throw std::logic_error("no summary");
          seconds.push_back(t1 - t0);
        }
        return seconds;
      },
      py::arg("scene"), py::arg("repeats"));
}

} // namespace coulomb2d::python
