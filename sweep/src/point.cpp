// One sweep point: scene from the base table and the axis values, run, summary (point.hpp).
#include "coulomb2d/sweep/point.hpp"

#include <toml++/toml.h>

#include <exception>

#include "coulomb2d/orbits/orbit_json.hpp"
#include "coulomb2d/orbits/periodic_orbit.hpp"
#include "coulomb2d/output.hpp"
#include "coulomb2d/scene_document.hpp"
#include "coulomb2d/scene_file.hpp"
#include "coulomb2d/solve.hpp"
#include "scene_keys.hpp"

namespace coulomb2d::sweep {

Scene point_scene(const Sweep& s, const std::vector<double>& axis_values) {
  // The base scene's document (as the reader parses it); the axis values are set in it and the
  // reader reads it with every rule: no text in between, the values are the doubles themselves.
  toml::table t = parse_scene_document(s.base_text, s.base_name);
  std::vector<std::vector<std::string>> keys;
  for (const Axis& a : s.axes) keys.push_back(a.keys);
  detail::apply_point(t, keys, axis_values);
  return read_scene_document(std::move(t), s.base_name, s.base_overrides);
}

PointResult run_point(const Scene& scene) {
  PointResult r;
  try {
    // As `coulomb2d run` without --out: only the last two periods are recorded (the analysis
    // needs one and the periodic residual the one before).
    SolveOptions options;
    options.record_from = summary_record_from(scene);
    const Solution sol = solve(scene, options);
    r.status = std::string(to_string(sol.status));
    r.message = sol.message;
    r.summary = summary_json(scene, sol, analyse(scene, sol), false);
  } catch (const SceneError& e) {
    r.status = "invalid";
    r.message = e.what();
  } catch (const std::exception& e) {
    r.status = "error";
    r.message = e.what();
  }
  return r;
}

PointResult orbit_point(const Scene& scene) {
  PointResult r;
  try {
    if (!scene.forcing.harmonic_only() || !statistics_period(scene)) {
      r.status = "invalid";
      r.message = !scene.forcing.harmonic_only()
                      ? "forcing: an orbit needs harmonic forcing (a time series has no period map)"
                      : "run.period: the forcing frequencies have no common period; an orbit "
                        "needs one";
      return r;
    }
    orbits::PeriodicOrbit orb;
    try {
      orb = orbits::periodic_orbit(scene);
    } catch (const SceneError& e) {
      // the scene was valid: an iterate of the orbit solver left the valid range (a diverging
      // Newton iteration), a failure of the orbit, not of the input
      r.status = std::string(orbits::to_string(orbits::OrbitStatus::failed));
      r.message = std::string("the orbit solver diverged: ") + e.what();
      return r;
    }
    r.status = orb.converged ? "finished" : std::string(orbits::to_string(orb.status));
    r.message = orb.message;
    r.summary = orbits::orbit_json(scene, orb);
  } catch (const SceneError& e) {
    r.status = "invalid";
    r.message = e.what();
  } catch (const std::exception& e) {
    r.status = "error";
    r.message = e.what();
  }
  return r;
}

PointResult evaluate(const Sweep& s, const std::vector<double>& axis_values) {
  Scene scene;
  try {
    scene = point_scene(s, axis_values);
  } catch (const SceneError& e) {
    // The point's own keys are in the row: the message from the key on, without the file and a
    // line of the re-written table.
    const std::string w = e.what();
    const std::size_t at = w.find(": " + e.key());
    return PointResult{"invalid", at == std::string::npos ? w : w.substr(at + 2), std::nullopt};
  }
  return s.what == What::orbit ? orbit_point(scene) : run_point(scene);
}

Row evaluate_row(const Sweep& s, std::size_t index) {
  const PointResult r = evaluate(s, s.values(index));
  return make_row(s, index, r.status, r.message, r.summary ? &*r.summary : nullptr);
}

} // namespace coulomb2d::sweep
