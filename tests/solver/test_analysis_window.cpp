// The window the statistics describe (analysis.hpp, WindowKind) and the summary's text. On
// synthetic solutions, so that the expected numbers are known exactly:
//  - a run shorter than a period is not extrapolated (Fig. 6 with duration 3 reported 10.47 stops
//    per period and orbit "ellipse": one stop in 0.095 of a period, divided by 0.095);
//  - a run that did not finish has no statistics (Fig. 6 over 1e5 periods stopped at the step
//    budget and reported orbit "rest", max|x| 0 and the start state as its final state);
//  - without a statistics period the window is the whole run, and the summary says so;
//  - text that is not UTF-8 (a Latin-1 file name) is replaced, and the summary says where.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "coulomb2d/analysis.hpp"
#include "coulomb2d/output.hpp"

using namespace coulomb2d;

namespace {

constexpr double pi = std::numbers::pi;

// Period 10 (Omega = 2 pi / 10), exact stick intervals `rest`, samples every 0.5 on [0, t_end].
Solution synthetic(double t_end, std::initializer_list<Interval> rest) {
  Solution sol;
  sol.solver = "synthetic";
  sol.exact_stick = true;
  for (int i = 0; 0.5 * i <= t_end; ++i) {
    const double t = 0.5 * i;
    Sample s;
    s.t = t;
    bool stuck = false;
    for (const Interval& r : rest) stuck = stuck || (t >= r.begin && t <= r.end);
    // x = sin-like motion so that the orbit is not at rest; v = 0 where stuck
    s.state = {std::sin(0.3 * t), 0.5 * std::cos(0.3 * t), stuck ? 0.0 : 0.2, 0.0};
    sol.samples.push_back(s);
  }
  for (const Interval& r : rest) sol.stick_intervals.push_back({r.begin, r.end, {0.1, 0.0}});
  sol.t_end = sol.samples.back().t;
  return sol;
}

Scene period_ten() {
  Scene scene;
  scene.system.xi_x = 0.5;
  scene.system.xi_y = 0.5;
  scene.system.mu_s = 0.4;
  scene.system.mu_k = 0.4;
  scene.forcing.x = AxisForcing::harmonic(1.0, 2 * pi / 10, 0.0);
  scene.run.model = Model::exact;
  return scene;
}

} // namespace

TEST(AnalysisWindow, AShortRunIsNotExtrapolatedToAPeriod) {
  Scene scene = period_ten();
  scene.run.duration = 3.0;
  const Solution sol = synthetic(3.0, {{1.0, 1.5}});
  const Analysis an = analyse(scene, sol);
  EXPECT_EQ(an.window_kind, WindowKind::short_run);
  EXPECT_EQ(an.window.begin, 0.0);
  EXPECT_EQ(an.window.end, 3.0);
  EXPECT_NEAR(an.window_periods, 0.3, 1e-15);
  EXPECT_EQ(an.stops_in_window, 1.0);
  EXPECT_TRUE(std::isnan(an.stops_per_period)) << an.stops_per_period; // was 1 / 0.3
  EXPECT_TRUE(std::isnan(an.stops_per_x_cycle));
  EXPECT_TRUE(an.shape.orbit.empty()) << an.shape.orbit;
  EXPECT_NEAR(an.stick_fraction, 0.5 / 3.0, 1e-15); // of the window: a measured fraction
  const nlohmann::json j = summary_json(scene, sol, an, false);
  EXPECT_EQ(j["window_kind"], "short_run");
  EXPECT_TRUE(j["stops_per_period"].is_null());
  EXPECT_TRUE(j["orbit"].is_null());
  EXPECT_EQ(j["stops_in_window"], 1.0);
  EXPECT_NE(j["analysed"].get<std::string>().find("0.3 of a period"), std::string::npos)
      << j["analysed"];
}

TEST(AnalysisWindow, AWholePeriodIsAnalysedAsBefore) {
  Scene scene = period_ten();
  scene.run.periods = 2;
  const Solution sol = synthetic(20.0, {{4.5, 6.5}, {14.5, 16.5}});
  const Analysis an = analyse(scene, sol);
  EXPECT_EQ(an.window_kind, WindowKind::last_period);
  EXPECT_EQ(an.window.begin, 10.0);
  EXPECT_EQ(an.stops_per_period, 1.0);
  EXPECT_EQ(an.stops_in_window, 1.0);
  EXPECT_FALSE(an.shape.orbit.empty());
}

TEST(AnalysisWindow, ARunThatDidNotFinishHasNoStatistics) {
  Scene scene = period_ten();
  scene.run.periods = 4;
  Solution sol = synthetic(20.0, {{4.5, 6.5}, {14.5, 16.5}});
  sol.status = Status::step_budget;
  sol.message = "step budget exhausted";
  sol.t_end = 23.25;                          // the time reached, after the last recorded sample
  sol.final_state = {0.125, -0.25, 0.5, 0.0}; // the solver's state there (Solution::final_state)
  const Analysis an = analyse(scene, sol);
  EXPECT_EQ(an.window_kind, WindowKind::none);
  for (double v : {an.max_abs_x, an.max_abs_y, an.stops_per_period, an.stops_in_window,
                   an.stick_fraction, an.max_friction, an.steady_residual, an.window.begin})
    EXPECT_TRUE(std::isnan(v)) << v;
  EXPECT_FALSE(an.steady);
  EXPECT_TRUE(an.shape.orbit.empty());
  EXPECT_NEAR(an.periods, 2.325, 1e-15); // how far the run got, not how far it was meant to
  const nlohmann::json j = summary_json(scene, sol, an, false);
  for (const char* key :
       {"max_abs_x", "max_abs_y", "stops_per_period", "stick_fraction", "orbit", "window"})
    EXPECT_TRUE(j[key].is_null()) << key << " = " << j[key];
  // the state reached, not the last stored sample's nor the start state
  EXPECT_EQ(j["final_state"], nlohmann::json({23.25, 0.125, -0.25, 0.5, 0.0}));
  EXPECT_EQ(j["t_end"], 23.25);
  EXPECT_EQ(j["status"], "step_budget");
  EXPECT_EQ(j["analysed"].get<std::string>().rfind("none: the run did not finish", 0), 0u);
}

TEST(AnalysisWindow, WithoutAPeriodTheWholeRunIsTheWindow) {
  Scene scene = period_ten();
  scene.forcing.y = AxisForcing::harmonic(1.0, 2 * pi / 10 * std::sqrt(2.0), 0.0);
  scene.run.duration = 20.0;
  ASSERT_FALSE(statistics_period(scene)) << "the frequencies must have no common period";
  const Solution sol = synthetic(20.0, {{4.5, 6.5}, {14.5, 16.5}});
  const Analysis an = analyse(scene, sol);
  EXPECT_EQ(an.window_kind, WindowKind::whole_run);
  EXPECT_EQ(an.window.begin, 0.0);
  EXPECT_EQ(an.window.end, 20.0);
  EXPECT_EQ(an.stops_in_window, 2.0);
  EXPECT_EQ(an.stops_per_period, 2.0); // per window
  const nlohmann::json j = summary_json(scene, sol, an, false);
  EXPECT_NE(j["analysed"].get<std::string>().find("transient included"), std::string::npos);
  EXPECT_TRUE(j["period"].is_null());
}

TEST(SummaryText, InvalidUtf8IsReplacedAndNamed) {
  Scene scene = period_ten();
  scene.run.periods = 2;
  scene.source = "caf\xe9.toml"; // a Latin-1 file name
  const Solution sol = synthetic(20.0, {});
  const nlohmann::json j = summary_json(scene, sol, analyse(scene, sol), true);
  EXPECT_EQ(j["scene"], "caf\xEF\xBF\xBD.toml");
  EXPECT_EQ(j["replaced_invalid_utf8"], nlohmann::json::array({"scene"}));
  EXPECT_NO_THROW((void)j.dump()); // nlohmann threw type_error 316 here
}

TEST(SummaryText, ValidUtf8) {
  bool r = false;
  EXPECT_EQ(valid_utf8("plain, \xC3\xA9t\xC3\xA9, \xE2\x82\xAC, \xF0\x9F\x98\x80", &r),
            "plain, \xC3\xA9t\xC3\xA9, \xE2\x82\xAC, \xF0\x9F\x98\x80");
  EXPECT_FALSE(r);
  const std::string fffd = "\xEF\xBF\xBD";
  for (const auto& [in, out] : std::vector<std::pair<std::string, std::string>>{
           {"\xC0\xAF", fffd + fffd},                       // overlong '/'
           {"\xE0\x80\xAF", fffd + fffd + fffd},            // overlong
           {"\xED\xA0\x80", fffd + fffd + fffd},            // a surrogate, U+D800
           {"\xF4\x90\x80\x80", fffd + fffd + fffd + fffd}, // above U+10FFFF
           {"a\xC3", "a" + fffd},                           // truncated
           {"\xFF"
            "b",
            fffd + "b"}}) {
    bool replaced = false;
    EXPECT_EQ(valid_utf8(in, &replaced), out);
    EXPECT_TRUE(replaced);
  }
}
