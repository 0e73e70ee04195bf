// validate_scene on scenes built in code, the common forcing period, the "did you mean" hint.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <string>

#include "coulomb2d/forcing.hpp"
#include "coulomb2d/scene_file.hpp"

namespace c2 = coulomb2d;

namespace {

std::string error_key(const c2::Scene& s) {
  try {
    c2::validate_scene(s);
  } catch (const c2::SceneError& e) {
    return e.key();
  }
  return "";
}

c2::Scene fig6() {
  c2::Scene s;
  s.system = c2::System{.xi_x = 1.0, .xi_y = 1.0, .mu_k = 0.4, .mu_s = 0.4};
  s.forcing.x = c2::AxisForcing::harmonic(0.5, 0.2, 0.0);
  s.forcing.y = c2::AxisForcing::harmonic(0.5, 0.2, std::numbers::pi / 4);
  return s;
}

constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

} // namespace

TEST(ValidateScene, DefaultsAndFig6AreValid) {
  EXPECT_EQ(error_key(c2::Scene{}), "");
  EXPECT_EQ(error_key(fig6()), "");
}

TEST(ValidateScene, ValueRulesNameTheTomlKey) {
  struct Case {
    void (*edit)(c2::Scene&);
    const char* key;
  };
  const Case cases[] = {
      {[](c2::Scene& s) { s.system.xi_x = -1; }, "system.xi_x"},
      {[](c2::Scene& s) { s.system.xi_y = not_a_number; }, "system.xi_y"},
      {[](c2::Scene& s) { s.system.mu_k = -0.1; }, "system.mu_k"},
      {[](c2::Scene& s) { s.system.mu_s = 0.3; }, "system.mu_s"},
      {[](c2::Scene& s) { s.system.mu_s = inf; }, "system.mu_s"},
      {[](c2::Scene& s) { s.forcing.x = c2::AxisForcing::harmonic(1e13, 1, 0); }, "forcing.x.beta"},
      {[](c2::Scene& s) { s.forcing.y = c2::AxisForcing::harmonic(1, 0, 0); }, "forcing.y.Omega"},
      {[](c2::Scene& s) { s.forcing.y = c2::AxisForcing::harmonic(1, 1, not_a_number); },
       "forcing.y.phi"},
      {[](c2::Scene& s) {
         s.forcing.x = c2::AxisForcing({{1, 1, 0}, {1, -2, 0}});
       },
       "forcing.x.harmonics[1].Omega"},
      {[](c2::Scene& s) { s.start[c2::ivy] = 1e13; }, "start.vy"},
      {[](c2::Scene& s) { s.run.alpha = 0; }, "run.alpha"},
      {[](c2::Scene& s) { s.run.periods = 0; }, "run.periods"},
      {[](c2::Scene& s) { s.run.periods = 1e12; }, "run.periods"},
      {[](c2::Scene& s) { s.run.period = -1; }, "run.period"},
      {[](c2::Scene& s) { s.run.duration = inf; }, "run.duration"},
      {[](c2::Scene& s) { s.run.rtol = 1; }, "run.rtol"},
      {[](c2::Scene& s) { s.run.atol = 0; }, "run.atol"},
      {[](c2::Scene& s) { s.run.dt = 0; }, "run.dt"},
      {[](c2::Scene& s) { s.run.theta = 0.4; }, "run.theta"},
      {[](c2::Scene& s) { s.run.stick_speed = 1; }, "run.stick_speed"},
      {[](c2::Scene& s) { s.run.stick_min_duration = -1e-9; }, "run.stick_min_duration"},
      {[](c2::Scene& s) { s.run.max_steps = 0; }, "run.max_steps"},
      {[](c2::Scene& s) {
         s.run.model = c2::Model::exact;
         s.run.method = c2::Method::rk4;
       },
       "run.method"},
      {[](c2::Scene& s) { s.run.method = c2::Method::dopri5; }, "run.method"}, // model exact
      {[](c2::Scene& s) {
         s.run.model = c2::Model::xia;
         s.run.method = c2::Method::event;
       },
       "run.method"},
      {[](c2::Scene& s) { s.forcing.y = c2::AxisForcing::harmonic(0.5, 0.2 * std::sqrt(2.0), 0); },
       "run.period"},
  };
  for (const Case& c : cases) {
    c2::Scene s = fig6();
    c.edit(s);
    EXPECT_EQ(error_key(s), c.key);
  }
}

TEST(ValidateScene, SceneBuiltInCodeHasNoFile) {
  c2::Scene s = fig6();
  s.run.alpha = -5;
  try {
    c2::validate_scene(s);
    FAIL();
  } catch (const c2::SceneError& e) {
    EXPECT_EQ(e.file(), "");
    EXPECT_EQ(std::string(e.what()),
              "<scene>: run.alpha = -5: must be a finite number > 0 and <= 1e12");
  }
  s.source = "built.toml";
  try {
    c2::validate_scene(s);
    FAIL();
  } catch (const c2::SceneError& e) {
    EXPECT_EQ(e.file(), "built.toml");
  }
}

TEST(ValidateScene, IncommensurateFrequenciesWithPeriodOrDuration) {
  c2::Scene s = fig6();
  s.forcing.y = c2::AxisForcing::harmonic(0.5, 0.2 * std::sqrt(2.0), 0);
  s.run.period = 10.0;
  EXPECT_EQ(error_key(s), "");
  s.run.period.reset();
  s.run.duration = 100.0;
  EXPECT_EQ(error_key(s), "");
}

// ---- the common forcing period ----

TEST(CommonPeriod, TwoFrequencies) {
  const double pi = std::numbers::pi;
  EXPECT_NEAR(*c2::common_period({0.3, 0.2}), 20 * pi, 1e-9);
  EXPECT_NEAR(*c2::common_period({0.5, 0.7}), 20 * pi, 1e-9);
  EXPECT_NEAR(*c2::common_period({0.2, 0.15}), 40 * pi, 1e-9);
  EXPECT_NEAR(*c2::common_period({0.2, 0.2}), 10 * pi, 1e-9);
  EXPECT_NEAR(*c2::common_period({0.2, 0.4}), 10 * pi, 1e-9);
}

TEST(CommonPeriod, Incommensurate) {
  EXPECT_FALSE(c2::common_period({1.0, std::sqrt(2.0)}));
  EXPECT_FALSE(c2::common_period({1.0, std::numbers::pi}));
}

TEST(CommonPeriod, SingleFrequency) {
  EXPECT_NEAR(*c2::common_period({0.2}), 10 * std::numbers::pi, 1e-9);
  EXPECT_NEAR(*c2::common_period({1.0}), 2 * std::numbers::pi, 1e-12);
}

TEST(CommonPeriod, ThreeFrequencies) {
  // 0.2, 0.3, 0.5: gcd 0.1.
  EXPECT_NEAR(*c2::common_period({0.2, 0.3, 0.5}), 20 * std::numbers::pi, 1e-9);
  // 1, 1.5, 2.25: gcd 0.25.
  EXPECT_NEAR(*c2::common_period({1.0, 1.5, 2.25}), 8 * std::numbers::pi, 1e-9);
  EXPECT_FALSE(c2::common_period({0.2, 0.3, 0.3 * std::sqrt(2.0)}));
}

TEST(CommonPeriod, NoFrequencyHasNoPeriod) {
  EXPECT_FALSE(c2::common_period({}));
}

TEST(CommonPeriod, StatisticsPeriodOfAScene) {
  c2::Scene s;
  s.forcing.x = c2::AxisForcing::harmonic(0.5, 0.3, 0);
  s.forcing.y = c2::AxisForcing::harmonic(0.5, 0.2, 0);
  EXPECT_NEAR(*c2::statistics_period(s), 20 * std::numbers::pi, 1e-9);
  EXPECT_NEAR(c2::run_duration(s), 40 * 20 * std::numbers::pi, 1e-6);
}

// ---- the "did you mean" hint ----

TEST(DidYouMean, EditDistance) {
  EXPECT_EQ(c2::edit_distance("mu_k", "mu_k"), 0);
  EXPECT_EQ(c2::edit_distance("mu_kk", "mu_k"), 1);  // insertion
  EXPECT_EQ(c2::edit_distance("mk_u", "mu_k"), 2);   // two substitutions
  EXPECT_EQ(c2::edit_distance("um_k", "mu_k"), 1);   // transposition
  EXPECT_EQ(c2::edit_distance("omega", "Omega"), 0); // case is ignored
  EXPECT_EQ(c2::edit_distance("", "abc"), 3);
  EXPECT_EQ(c2::edit_distance("periods", "period"), 1);
}

TEST(DidYouMean, ClosestMatch) {
  const std::vector<std::string> sys{"xi", "xi_x", "xi_y", "mu_s", "mu_k"};
  EXPECT_EQ(c2::closest_match("mu_kk", sys), "mu_k");
  EXPECT_EQ(c2::closest_match("MU_K", sys), "mu_k");
  EXPECT_EQ(c2::closest_match("xi_z", sys), "xi_x"); // first of the ties
  EXPECT_FALSE(c2::closest_match("friction", sys));
  EXPECT_EQ(c2::closest_match("stick_sped", {"stick_speed", "stick_min_duration"}), "stick_speed");
  EXPECT_FALSE(c2::closest_match("alphabet", {"alpha"})); // 3 edits
  EXPECT_EQ(c2::closest_match("alphabet", {"alpha"}, 3), "alpha");
}

TEST(DidYouMean, InMessages) {
  const auto what = [](const std::string& text) -> std::string {
    try {
      c2::parse_scene(text, "hint.toml");
    } catch (const c2::SceneError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(what("[system]\nmu_kk = 0.4\n").find("system.mu_kk: unknown key; did you mean 'mu_k'?"),
            std::string::npos);
  EXPECT_NE(what("[sytem]\nmu_k = 0.4\n").find("sytem: unknown key; did you mean 'system'?"),
            std::string::npos);
  EXPECT_NE(
      what("[system]\nmu_k = 0\n[forcing.x]\nbeta = 1\nomega = 1\n").find("did you mean 'Omega'?"),
      std::string::npos);
  EXPECT_NE(what("[system]\nmu_k = 0\n[run]\nmodel = \"xai\"\n").find("did you mean 'xia'?"),
            std::string::npos);
  // A key of another section: no near miss here, but where it belongs.
  EXPECT_NE(what("[system]\nmu_k = 0\nalpha = 5\n").find("'alpha' belongs in [run]"),
            std::string::npos);
  // Far from every key: no hint, but the list of allowed keys.
  const std::string far = what("[system]\nmu_k = 0\nfrobnicate = 1\n");
  EXPECT_EQ(far.find("did you mean"), std::string::npos);
  EXPECT_NE(far.find("[system] allows: xi, xi_x, xi_y, mu_s, mu_k"), std::string::npos);
}

// A series built in code obeys the file's rules: it needs run.period or run.duration, it must
// cover the run (start at t <= 0, end after the run) unless it is extended.
TEST(ValidateScene, TimeSeriesForcing) {
  c2::Scene s = fig6();
  auto series = std::make_shared<const c2::Series>(std::vector<double>{0.0, 50.0, 100.0},
                                                   std::vector<double>{0.0, 1.0, 0.0},
                                                   c2::Series::Interpolation::linear);
  s.forcing.y = c2::AxisForcing({}, series);
  EXPECT_EQ(error_key(s), "run.period");
  s.run.duration = 100.0;
  EXPECT_EQ(error_key(s), "");
  s.run.duration = 100.5;
  EXPECT_EQ(error_key(s), "run.duration");
  s.run.duration.reset();
  s.run.period = 10.0;
  s.run.periods = 10;
  EXPECT_EQ(error_key(s), "");
  s.run.periods = 11;
  EXPECT_EQ(error_key(s), "run.periods");
  s.run.periods = 10;
  s.forcing.y =
      c2::AxisForcing({}, std::make_shared<const c2::Series>(std::vector<double>{1.0, 100.0},
                                                             std::vector<double>{0.0, 1.0},
                                                             c2::Series::Interpolation::linear));
  EXPECT_EQ(error_key(s), "forcing.y.series"); // starts after t = 0
  s.forcing.y =
      c2::AxisForcing({}, std::make_shared<const c2::Series>(
                              std::vector<double>{1.0, 100.0}, std::vector<double>{0.0, 1.0},
                              c2::Series::Interpolation::linear, c2::Series::Extension::hold));
  s.run.periods = 1000;
  EXPECT_EQ(error_key(s), "");
}

// ---- one default everywhere, one set of rules ----

// A System written in code has the scene file's default: mu_s = mu_k.
TEST(SceneDefaults, StaticFrictionDefaultsToKinetic) {
  const c2::System sys{.xi_x = 1.0, .xi_y = 1.0, .mu_k = 0.3};
  EXPECT_EQ(sys.mu_s, 0.3);
  const c2::System both{.mu_k = 0.3, .mu_s = 0.5};
  EXPECT_EQ(both.mu_s, 0.5);
  EXPECT_EQ(c2::System{}.mu_s, 0.0);
  EXPECT_EQ(c2::RunSettings{}.model, c2::Model::exact);
  const c2::Scene file = c2::parse_scene("[system]\nmu_k = 0.3\n", "d.toml");
  EXPECT_EQ(file.system.mu_s, sys.mu_s);
  EXPECT_EQ(file.run.model, c2::RunSettings{}.model);
}
