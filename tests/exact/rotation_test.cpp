// Rotation invariance (docs/physics.md): rotating the forcing vector by an angle rotates the exact
// trajectory (within 1e-10). Also prints how far Xia's model and its isotropic variant are off.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coulomb2d/solve.hpp"
#include "coulomb2d/trajectory.hpp"
#include "helpers.hpp"

namespace coulomb2d {
namespace {

// R(angle) F(t) as two-harmonic axis forcings
Scene rotated_scene(const Scene& s, double angle) {
  const double c = std::cos(angle), sn = std::sin(angle);
  const Harmonic hx = s.forcing.x.harmonics().at(0), hy = s.forcing.y.harmonics().at(0);
  Scene r = s;
  r.forcing.x = AxisForcing({{c * hx.beta, hx.Omega, hx.phi}, {-sn * hy.beta, hy.Omega, hy.phi}});
  r.forcing.y = AxisForcing({{sn * hx.beta, hx.Omega, hx.phi}, {c * hy.beta, hy.Omega, hy.phi}});
  r.start = make_state(rotated(position(s.start), angle), rotated(velocity(s.start), angle));
  return r;
}

double deviation(const Solution& a, const Solution& b, double angle) {
  double worst = 0.0;
  for (const Sample& x : b.samples) {
    const Vec2 qa = rotated(position(interpolate(a, x.t)), angle);
    worst = std::max(worst, norm(qa - position(x.state)));
  }
  return worst;
}

TEST(Rotation, RotatingTheForcingRotatesTheExactTrajectory) {
  Scene s = test::exact_scene(1.0, 0.4, 0.3, 0.5, 0.5, 0.0, 0.3, 0.7, 0.0); // Fig. 8
  s.run.periods = 2;
  const Solution a = solve(s);
  ASSERT_TRUE(a.ok()) << a.message;
  for (double angle : {0.7, 2.0, -2.9}) {
    const Solution b = solve(rotated_scene(s, angle));
    ASSERT_TRUE(b.ok()) << b.message;
    const double d = deviation(a, b, angle);
    std::printf("[rotation] exact, angle %+.2f: max |R q - q_rot| = %.2e (events %zu / %zu)\n",
                angle, d, a.events.size(), b.events.size());
    // 1e-10 (issue 3): both runs are exact to rtol 1e-12 with events to ~1e-13; the quintic
    // Hermite interpolation of one of them adds ~1e-11
    EXPECT_LT(d, 1e-10);
  }
}

// No tolerance: a printed table of Xia's models' deviation from rotation invariance.
TEST(Rotation, XiaModelsTable) {
  Scene s = test::exact_scene(1.0, 0.4, 0.3, 0.5, 0.5, 0.0, 0.3, 0.7, 0.0);
  s.run.duration = 20.0;
  const double angle = 0.7;
  std::printf("[rotation] model           alpha   max |R q - q_rot| over t in [0, 20]\n");
  for (Model m : {Model::xia, Model::xia_isotropic}) {
    for (double alpha : {1e2, 1e3, 1e4}) {
      Scene x = s;
      x.run.model = m;
      x.run.method = Method::automatic;
      x.run.alpha = alpha;
      const Solution a = solve(x), b = solve(rotated_scene(x, angle));
      if (!a.ok() || !b.ok()) {
        std::printf("[rotation] %-14s %7.0e  (failed: %s %s)\n", std::string(to_string(m)).c_str(),
                    alpha, a.message.c_str(), b.message.c_str());
        continue;
      }
      std::printf("[rotation] %-14s %7.0e  %.3e\n", std::string(to_string(m)).c_str(), alpha,
                  deviation(a, b, angle));
    }
  }
}

} // namespace
} // namespace coulomb2d
