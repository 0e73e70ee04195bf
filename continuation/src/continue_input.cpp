// The input of the continue command and of Python's coulomb2d.continue_branch
// (continue_input.hpp).
#include "coulomb2d/continuation/continue_input.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <tuple>
#include <utility>

#include "coulomb2d/sweep/point.hpp"

namespace coulomb2d::continuation {

namespace {

std::string num(double v) {
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}

std::string joined(const std::vector<std::string>& keys) {
  std::string s;
  for (std::size_t i = 0; i < keys.size(); ++i) s += (i ? "," : "") + keys[i];
  return s;
}

} // namespace

std::vector<std::string> split_keys(const std::string& text) {
  std::vector<std::string> keys;
  std::size_t from = 0;
  for (std::size_t comma;; from = comma + 1) {
    comma = text.find(',', from);
    keys.push_back(text.substr(from, comma == std::string::npos ? comma : comma - from));
    if (comma == std::string::npos) break;
  }
  return keys;
}

Scene ContinueInput::scene_at(double p) const {
  return sweep::point_scene(axis, {p});
}

ContinueInput continue_input(const std::function<sweep::Sweep(const std::vector<std::string>&,
                                                              const std::string&)>& read_axis,
                             const ContinueArguments& a) {
  const auto flag = [&](const std::string& name) { return a.prefix + name; };
  const std::string from_flag = flag(a.from_name), to_flag = flag("to");
  ContinueInput in{read_axis(a.keys, flag("param")), a.keys, {}};
  const std::string file = in.axis.file.string();
  const std::string label = file.empty() ? std::string("<scene>") : file;
  const std::string param = joined(a.keys);
  const auto fail = [&](const std::string& key, const std::string& what,
                        const std::string& allowed) {
    throw SceneError(file, key, label + ": " + what, allowed);
  };

  if (!a.from || !a.to)
    fail(a.from ? "to" : a.from_name, from_flag + " and " + to_flag + " are required", "a number");
  const double from = *a.from, to = *a.to;
  for (const auto& [name, f, v] :
       {std::tuple{a.from_name, from_flag, from}, std::tuple{std::string("to"), to_flag, to}})
    if (!std::isfinite(v)) fail(name, f + " " + num(v) + ": must be finite", "a finite number");
  if (from == to)
    fail("to", from_flag + " = " + to_flag + " = " + num(to) + ": no interval",
         "a value other than " + from_flag);
  const double span = std::abs(to - from);
  if (a.step && !(std::isfinite(*a.step) && *a.step > 0.0 && *a.step <= span))
    fail("step",
         flag("step") + " " + num(*a.step) +
             ": must be a finite number > 0 and <= |to - from| = " + num(span),
         "a finite number > 0 and <= |to - from|");
  if (a.rtol && !(std::isfinite(*a.rtol) && *a.rtol >= 1e-14 && *a.rtol <= 1e-6))
    fail("rtol", flag("rtol") + " " + num(*a.rtol) + ": must be a number in [1e-14, 1e-6]",
         "a number in [1e-14, 1e-6]");
  if (a.max_points < 2 || a.max_points > 1000000)
    fail(a.max_points_name,
         flag(a.max_points_name) + " " + std::to_string(a.max_points) +
             ": must be an integer 2 ... 1000000",
         "an integer 2 ... 1000000");

  // Both ends must be scenes the reader accepts, with harmonic forcing and a common period.
  for (const auto& [f, v] : {std::pair{from_flag, from}, std::pair{to_flag, to}}) {
    Scene s;
    try {
      s = in.scene_at(v);
    } catch (const SceneError& e) {
      fail(e.key(), f + " " + num(v) + " (" + param + "): " + sweep::message_from_key(e),
           e.allowed());
    }
    if (!s.forcing.harmonic_only())
      fail("forcing", "forcing: continue needs harmonic forcing (a time series has no period map)",
           "harmonic forcing");
    if (!statistics_period(s))
      fail("run.period",
           f + " " + num(v) + " (" + param +
               "): the forcing frequencies have no common period; continue needs one",
           "a common period of the forcing");
    if (s.run.model == Model::exact && s.run.method == Method::moreau)
      fail("run.method",
           "run.method = \"moreau\": the orbit's period map runs the exact law itself; allowed: "
           "auto, event",
           "auto, event");
  }

  in.options.from = from;
  in.options.to = to;
  in.options.step = a.step.value_or(0.0);
  in.options.rtol = a.rtol;
  in.options.max_points = static_cast<int>(a.max_points);
  return in;
}

} // namespace coulomb2d::continuation
