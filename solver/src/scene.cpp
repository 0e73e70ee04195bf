// Names of the enumerations, the method and tolerance defaults, the period and the run length.
#include "coulomb2d/scene.hpp"

#include <array>
#include <numbers>
#include <utility>

#include "coulomb2d/solution.hpp"

namespace coulomb2d {

namespace {
constexpr std::array<std::pair<Model, std::string_view>, 3> model_names{
    {{Model::xia, "xia"}, {Model::xia_isotropic, "xia-isotropic"}, {Model::exact, "exact"}}};
constexpr std::array<std::pair<Method, std::string_view>, 6> method_names{
    {{Method::automatic, "auto"},
     {Method::dopri5, "dopri5"},
     {Method::rk4, "rk4"},
     {Method::rosenbrock4, "rosenbrock4"},
     {Method::event, "event"},
     {Method::moreau, "moreau"}}};
constexpr std::array<std::pair<StickResultant, std::string_view>, 2> reading_names{
    {{StickResultant::consistent, "consistent"}, {StickResultant::literal, "literal"}}};

template <class E, std::size_t N>
std::string_view name_of(const std::array<std::pair<E, std::string_view>, N>& names, E e) {
  for (auto [v, n] : names)
    if (v == e) return n;
  return "?";
}
template <class E, std::size_t N>
std::optional<E> value_of(const std::array<std::pair<E, std::string_view>, N>& names,
                          std::string_view s) {
  for (auto [v, n] : names)
    if (n == s) return v;
  return std::nullopt;
}
} // namespace

std::string_view to_string(Model m) {
  return name_of(model_names, m);
}
std::string_view to_string(Method m) {
  return name_of(method_names, m);
}
std::string_view to_string(StickResultant r) {
  return name_of(reading_names, r);
}
std::optional<Model> parse_model(std::string_view s) {
  return value_of(model_names, s);
}
std::optional<Method> parse_method(std::string_view s) {
  return value_of(method_names, s);
}
std::optional<StickResultant> parse_stick_resultant(std::string_view s) {
  return value_of(reading_names, s);
}

std::string_view to_string(Status s) {
  switch (s) {
  case Status::finished:
    return "finished";
  case Status::step_underflow:
    return "step_underflow";
  case Status::step_budget:
    return "step_budget";
  case Status::non_finite:
    return "non_finite";
  case Status::chattering:
    return "chattering";
  }
  return "?";
}
std::string_view to_string(EventKind k) {
  switch (k) {
  case EventKind::stop:
    return "stop";
  case EventKind::breakaway:
    return "breakaway";
  case EventKind::reversal:
    return "reversal";
  }
  return "?";
}
std::string_view to_string(Mode m) {
  return m == Mode::stick ? "stick" : "slip";
}

Method effective_method(const RunSettings& run) {
  if (run.method != Method::automatic) return run.method;
  return run.model == Model::exact ? Method::event : Method::dopri5;
}

double effective_rtol(const RunSettings& run) {
  if (run.rtol) return *run.rtol;
  return run.model == Model::exact ? 1e-12 : 1e-8;
}

double effective_atol(const RunSettings& run) {
  return run.atol ? *run.atol : effective_rtol(run) / 100.0;
}

std::optional<double> statistics_period(const Scene& scene) {
  if (scene.run.period) return scene.run.period;
  if (!scene.forcing.harmonic_only()) return std::nullopt; // a time series has no period
  std::vector<double> w = scene.forcing.x.frequencies();
  for (double o : scene.forcing.y.frequencies()) w.push_back(o);
  if (w.empty()) return 2.0 * std::numbers::pi; // unforced: the natural period
  return common_period(w);
}

double run_duration(const Scene& scene) {
  if (scene.run.duration) return *scene.run.duration;
  const auto T = statistics_period(scene);
  return T ? scene.run.periods * *T : 0.0;
}

} // namespace coulomb2d
