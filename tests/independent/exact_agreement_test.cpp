// The exact solver against the independent reference (compare.hpp): the paper's scenes of
// Figs. 6, 7 (both) and 8, mu_s > mu_k, unequal damping with unequal frequencies, and random
// stick-slip scenes (fixed seeds; a larger set under the label slow: slow/).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "compare.hpp"
#include "coulomb2d/independent/reference.hpp"
#include "coulomb2d/scene_file.hpp"
#include "random_scenes.hpp"

namespace coulomb2d {
namespace {

Scene paper_scene(const std::string& name) {
  Scene s = read_scene(std::string(COULOMB2D_SOURCE_DIR) + "/reproductions/scenes/" + name);
  s.run.model = Model::exact; // the scenes name xia where they reproduce it
  s.run.method = Method::event;
  return s;
}

TEST(ExactAgreement, PaperFigures) {
  for (const char* name : {"fig6.toml", "fig7_left.toml", "fig7_right.toml", "fig8.toml"}) {
    const auto g = test::expect_agreement(paper_scene(name), name);
    EXPECT_GT(g.sticks, 10u) << name << ": a stick-slip orbit";
  }
}

TEST(ExactAgreement, StaticAboveKinetic) {
  // Fig. 6's forcing with mu_s 0.5 > mu_k 0.35: stops with mu_k < |F_in| <= mu_s
  Scene s = paper_scene("fig6.toml");
  s.system.mu_s = 0.5;
  s.system.mu_k = 0.35;
  s.run.periods = 6;
  const auto g = test::expect_agreement(s, "fig6 mu_s 0.5 mu_k 0.35");
  EXPECT_GT(g.sticks, 4u);
}

TEST(ExactAgreement, ATurningStopFarFromItsForce) {
  // A free slide across the spring's pull: q = (0.05, 0), v = (0, 0.3), no forcing, mu 0.4. At
  // the stop |F_in| = |q| ~ 0.06 << mu_k, so the direction relaxes towards F_in only like
  // (t* - t)^0.15 and still makes a large angle with it when the speed is small: the stop's
  // extrapolation must bound the error of that turning (with the turning term dropped from its
  // bound, mutant stop-error-without-turning, it extrapolates early). The event solver at rtol
  // 1e-12 against the reference at 1e-13: the solver's stop time carries its velocity error over
  // the deceleration rate, ~1e-14/0.35 = 3e-14, and the position ~1e-14: 3e-12 and 1e-12 allow
  // 100x (measured 1.2e-14, 1.4e-14 and 8e-15; the mutant: 1.8e-9, 1.2e-10).
  for (const double xi : {0.0, 0.3}) {
    Scene s;
    s.system.xi_x = s.system.xi_y = xi;
    s.system.mu_s = s.system.mu_k = 0.4;
    s.forcing.x = AxisForcing::harmonic(0.0, 1.0, 0.0);
    s.forcing.y = AxisForcing::harmonic(0.0, 1.0, 0.0);
    s.start = {0.05, 0.0, 0.0, 0.3};
    s.run.duration = 2.0;
    const Solution a = test::run_exact(s, 1e-12);
    ASSERT_TRUE(a.ok()) << a.message;
    independent::Options o;
    o.rtol = 1e-13;
    const independent::Orbit r = independent::integrate(s, 2.0, o);
    ASSERT_TRUE(r.ok) << r.message;
    ASSERT_FALSE(a.events.empty());
    ASSERT_FALSE(r.events.empty());
    const Event& e = a.events.front();
    const independent::Event& f = r.events.front();
    ASSERT_EQ(e.kind, EventKind::stop);
    ASSERT_EQ(f.kind, independent::EventKind::stop);
    std::printf("[turning stop xi %.1f] dt %.3g dq %.3g (reference estimate %.3g)\n", xi,
                std::abs(e.t - f.t), std::hypot(e.position.x - f.x, e.position.y - f.y),
                r.error_estimate.event_time);
    EXPECT_NEAR(e.t, f.t, 3e-12) << "xi " << xi;
    EXPECT_NEAR(e.position.x, f.x, 1e-12) << "xi " << xi;
    EXPECT_NEAR(e.position.y, f.y, 1e-12) << "xi " << xi;
  }
}

TEST(ExactAgreement, UnequalDampingAndFrequencies) {
  // xi_x 0.3, xi_y 0.9 (the per-axis damping of Eq. 23 must not be mixed up), Omega 0.5 / 0.35
  // (T = 2 pi/0.05 = 125.7), mu_s 0.35 > mu_k 0.25
  Scene s;
  s.title = "unequal damping";
  s.system.xi_x = 0.3;
  s.system.xi_y = 0.9;
  s.system.mu_s = 0.35;
  s.system.mu_k = 0.25;
  s.forcing.x = AxisForcing({Harmonic{0.6, 0.5, 0.3}});
  s.forcing.y = AxisForcing({Harmonic{0.45, 0.35, 1.1}});
  s.run.model = Model::exact;
  s.run.method = Method::event;
  s.run.periods = 2;
  const auto g = test::expect_agreement(s, "xi 0.3/0.9, Omega 0.5/0.35");
  EXPECT_GT(g.sticks, 2u);
}

TEST(ExactAgreement, RandomStickSlipScenes) {
  std::mt19937_64 rng(20261216);
  int done = 0;
  for (int drawn = 0; done < 3 && drawn < 30; ++drawn) {
    const Scene s = test::random_scene(rng);
    const auto g = test::expect_agreement(s, "random " + std::to_string(drawn));
    if (g.sticks > 0) ++done;
  }
  EXPECT_EQ(done, 3);
}

} // namespace
} // namespace coulomb2d
