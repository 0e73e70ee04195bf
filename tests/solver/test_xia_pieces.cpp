// Xia's model piece by piece: Eqs. (6)/(13), (14), (16), (23), (24)-(26), (28)-(30).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "coulomb2d/xia_model.hpp"

using namespace coulomb2d;
constexpr double pi = std::numbers::pi;

TEST(InputForce, Eq23) {
  const System sys{.xi_x = 0.5, .xi_y = 0.25, .mu_k = 0.3, .mu_s = 0.4};
  const Vec2 F = input_force(sys, {1.0, -2.0}, {0.1, 0.2}, {0.4, -0.8});
  EXPECT_DOUBLE_EQ(F.x, 1.0 - 0.5 * 0.4 - 0.1);
  EXPECT_DOUBLE_EQ(F.y, -2.0 - 0.25 * -0.8 - 0.2);
}

TEST(FrictionDirectionAngle, FourQuadrantsAndAxes) {
  const double r = std::sqrt(2.0);
  EXPECT_DOUBLE_EQ(direction_angle(1, 1), pi / 4);
  EXPECT_DOUBLE_EQ(direction_angle(-1, 1), 3 * pi / 4);
  EXPECT_DOUBLE_EQ(direction_angle(-1, -1), -3 * pi / 4);
  EXPECT_DOUBLE_EQ(direction_angle(1, -1), -pi / 4);
  EXPECT_DOUBLE_EQ(direction_angle(r, 0), 0.0);
  EXPECT_DOUBLE_EQ(direction_angle(0, r), pi / 2);
  EXPECT_DOUBLE_EQ(direction_angle(-r, 0), pi);
  EXPECT_DOUBLE_EQ(direction_angle(0, -r), -pi / 2);
}

TEST(FrictionDirectionAngle, ErratumOfEq6AndEq13) {
  // The printed Eq. (6)/(13) agrees with atan2 in quadrants I, IV and III (mod 2 pi)...
  auto same_direction = [](double a, double b) {
    return std::abs(std::cos(a) - std::cos(b)) < 1e-15 &&
           std::abs(std::sin(a) - std::sin(b)) < 1e-15;
  };
  EXPECT_TRUE(same_direction(friction_direction_angle_as_printed(1, 2), direction_angle(1, 2)));
  EXPECT_TRUE(same_direction(friction_direction_angle_as_printed(1, -2), direction_angle(1, -2)));
  EXPECT_TRUE(same_direction(friction_direction_angle_as_printed(-1, -2), direction_angle(-1, -2)));
  // ... but in quadrant II (x' < 0, y' >= 0) pi - atan(y'/x') points into quadrant I:
  const double printed = friction_direction_angle_as_printed(-1, 2); // pi - atan(-2) = pi + 1.107
  EXPECT_FALSE(same_direction(printed, direction_angle(-1, 2)));
  EXPECT_NEAR(printed, pi + std::atan(2.0), 1e-15);
  // The intended branch pi + atan(y'/x') is the atan2 direction:
  EXPECT_TRUE(same_direction(pi + std::atan(2.0 / -1.0), direction_angle(-1, 2)));
}

TEST(FrictionDirectionAngle, Eq14VelocityThenInputForceThenUndefined) {
  EXPECT_DOUBLE_EQ(*friction_direction_angle({0.0, 1.0}, {1.0, 0.0}), pi / 2); // from velocity
  EXPECT_DOUBLE_EQ(*friction_direction_angle({0.0, 0.0}, {-1.0, 0.0}), pi);    // from F_in
  EXPECT_FALSE(friction_direction_angle({0.0, 0.0}, {0.0, 0.0}).has_value());  // the empty set
  // Reading of item 4: one zero velocity component is still motion.
  EXPECT_DOUBLE_EQ(*friction_direction_angle({1e-300, 0.0}, {0.0, 1.0}), 0.0);
}

TEST(Sech, Eq24) {
  EXPECT_DOUBLE_EQ(sech(0.0), 1.0);
  EXPECT_NEAR(sech(1.0), 2.0 / (std::exp(-1.0) + std::exp(1.0)), 1e-16);
  EXPECT_DOUBLE_EQ(sech(-3.0), sech(3.0));
  EXPECT_EQ(sech(1e9), 0.0); // overflow gives the limit, not NaN
  EXPECT_EQ(sech(-std::numeric_limits<double>::infinity()), 0.0);
}

namespace {
XiaParameters params(double mu_s, double mu_k, double alpha = 1000.0, bool iso = false,
                     StickResultant r = StickResultant::consistent) {
  return XiaParameters{System{.xi_x = 0.5, .xi_y = 0.5, .mu_k = mu_k, .mu_s = mu_s}, alpha, iso, r};
}
} // namespace

TEST(XiaBranches, StuckBranchEq16HoldsTheMassAtRest) {
  // At rest with |F_in| < mu_s: Eq. (16), friction = F_in, no acceleration (consistent reading).
  const XiaForces f = xia_forces(params(0.4, 0.3), {0.2, 0.1}, {0, 0}, {0, 0});
  EXPECT_TRUE(f.stuck_branch);
  EXPECT_EQ(f.F_r.x, 0.0);
  EXPECT_EQ(f.F_r.y, 0.0);
  EXPECT_DOUBLE_EQ(f.friction.x, 0.2);
  EXPECT_DOUBLE_EQ(f.friction.y, 0.1);
}

TEST(XiaBranches, LiteralReadingPushesAStuckMass) {
  // docs/physics.md, errata 5: Eqs. (21)-(22) with (17) read literally give F_l = F_in - mu_s
  // e_theta, a push of magnitude mu_s - |F_in| against F_in on a mass that should stay at rest.
  const XiaForces f =
      xia_forces(params(0.4, 0.3, 1e3, false, StickResultant::literal), {0.3, 0.0}, {0, 0}, {0, 0});
  EXPECT_TRUE(f.stuck_branch);
  EXPECT_NEAR(f.F_r.x, 0.3 - 0.4, 1e-15);
  EXPECT_EQ(f.F_r.y, 0.0);
}

TEST(XiaBranches, BreakawayEq28And29) {
  const System sys{.xi_x = 0.0, .xi_y = 0.0, .mu_k = 0.3, .mu_s = 0.4};
  EXPECT_FALSE(breakaway_condition(sys, {0.3, 0.2})); // |F_in| = 0.36 < 0.4
  EXPECT_TRUE(breakaway_condition(sys, {0.3, 0.3}));  // 0.42 > 0.4
  // At rest beyond mu_s the consistent stick resultant accelerates along F_in by |F_in| - mu_s.
  const XiaForces f = xia_forces(params(0.4, 0.3), {0.6, 0.0}, {0, 0}, {0, 0});
  EXPECT_FALSE(f.stuck_branch);
  EXPECT_NEAR(f.F_r.x, 0.2, 1e-15);
}

TEST(XiaBranches, SlidingFarFromRestIsKinetic) {
  // |alpha v| >> 1: sech ~ 0, F_r = F_h = F_in - mu_k v/|v| (Eqs. 15, 19-20).
  const XiaForces f = xia_forces(params(0.4, 0.3, 1e3), {1.0, 0.5}, {0.1, 0.0}, {0.3, 0.4});
  const Vec2 F_in = f.F_in;
  EXPECT_NEAR(f.F_r.x, F_in.x - 0.3 * 0.6, 1e-12);
  EXPECT_NEAR(f.F_r.y, F_in.y - 0.3 * 0.8, 1e-12);
  EXPECT_NEAR(norm(f.friction), 0.3, 1e-12);
}

TEST(XiaBranches, PerComponentWeightIsNotIsotropic) {
  // Eqs. (25)-(26) weight x' and y' separately: sliding along y with x' tiny, the x component
  // sees the stick resultant. The isotropic variant weights both with sech(alpha |v|).
  const auto p = params(0.4, 0.4, 1e3);
  auto pi_ = params(0.4, 0.4, 1e3, true);
  const Vec2 v{1e-6, 0.5};
  const XiaForces a = xia_forces(p, {0.1, 1.0}, {0, 0}, v),
                  b = xia_forces(pi_, {0.1, 1.0}, {0, 0}, v);
  EXPECT_NEAR(a.weight.x, sech(1e-3), 1e-15);
  EXPECT_NEAR(a.weight.y, 0.0, 1e-200);
  EXPECT_EQ(b.weight.x, b.weight.y);
}

TEST(XiaBranches, StickConditionEq30) {
  const auto p = params(0.4, 0.3, 1e3);
  // Sliding slowly along the diagonal with a small input force: Eq. (30) declares stick.
  const Vec2 v{1e-9, 1e-9};
  EXPECT_TRUE(stick_condition_eq30(p, {0.1, 0.1}, v, friction_direction_angle(v, {0.1, 0.1})));
  EXPECT_FALSE(stick_condition_eq30(p, {0.5, 0.1}, v, friction_direction_angle(v, {0.5, 0.1})));
  // Item 7: it declares stick at a finite speed as long as |F_in| is small: v = 1e-9 * 1e6.
  const Vec2 fast{1e-3, 1e-3};
  EXPECT_TRUE(
      stick_condition_eq30(p, {0.1, 0.1}, fast, friction_direction_angle(fast, {0.1, 0.1})));
  // On an axis the other component reads |0| < |0|: Eq. (30) never holds for 1-D motion.
  const Vec2 vx{1e-9, 0.0};
  EXPECT_FALSE(stick_condition_eq30(p, {0.1, 0.0}, vx, friction_direction_angle(vx, {0.1, 0.0})));
}

TEST(XiaJacobian, MatchesCentralDifferences) {
  // The analytic Jacobian of the rosenbrock4 system against central differences, at states
  // away from v = 0 and |F_in| = mu_s (where the model is not differentiable). Central
  // differences with h = 1e-6 have error ~ h^2 |f'''| ~ 1e-12 * alpha^3 v-scale; we use alpha
  // = 10 so the third derivative stays O(1e3) and a 1e-6 tolerance is safe.
  for (bool iso : {false, true})
    for (auto reading : {StickResultant::consistent, StickResultant::literal}) {
      Scene scene;
      scene.system = System{.xi_x = 0.5, .xi_y = 0.7, .mu_k = 0.3, .mu_s = 0.4};
      scene.forcing.x = AxisForcing::harmonic(0.9, 0.3, 0.1);
      scene.forcing.y = AxisForcing::harmonic(0.6, 0.5, 0.4);
      scene.run.model = iso ? Model::xia_isotropic : Model::xia;
      scene.run.alpha = 10.0;
      scene.run.stick_resultant = reading;
      const XiaSystem sys(scene);
      const State s{0.05, -0.1, 0.07, -0.03};
      const double t = 1.3;
      double J[4][4], dfdt[4];
      sys.jacobian(s, t, J, dfdt);
      const double h = 1e-6;
      for (int c = 0; c < 4; ++c) {
        State sp = s, sm = s, fp{}, fm{};
        sp[c] += h;
        sm[c] -= h;
        sys(sp, fp, t);
        sys(sm, fm, t);
        for (int r = 0; r < 4; ++r)
          EXPECT_NEAR(J[r][c], (fp[r] - fm[r]) / (2 * h), 1e-6) << "r " << r << " c " << c;
      }
      State fp{}, fm{};
      sys(s, fp, t + h);
      sys(s, fm, t - h);
      for (int r = 0; r < 4; ++r) EXPECT_NEAR(dfdt[r], (fp[r] - fm[r]) / (2 * h), 1e-6);
    }
}
