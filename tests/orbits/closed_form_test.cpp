// The multipliers against the closed forms (reference/): the rotating-force circle (the
// rotating frame's quartic, Liouville's determinant) and Den Hartog's non-stop orbit (the in-line
// block's determinant e^(-xi T) ((F_t - mu_k)/(F_t + mu_k))^2 and its eigenvalues).
#include <gtest/gtest.h>

#include "coulomb2d/reference/circle_floquet.hpp"
#include "coulomb2d/reference/den_hartog_boundary.hpp"
#include "coulomb2d/reference/den_hartog_floquet.hpp"
#include "helpers.hpp"

namespace {

using namespace orbit_test;

// The largest distance between two multiplier sets, matched greedily to the nearest.
double set_distance(std::vector<std::complex<double>> a, std::vector<std::complex<double>> b) {
  double worst = 0.0;
  for (const auto& x : a) {
    std::size_t best = 0;
    for (std::size_t j = 1; j < b.size(); ++j)
      if (std::abs(b[j] - x) < std::abs(b[best] - x)) best = j;
    worst = std::max(worst, std::abs(b[best] - x));
    b.erase(b.begin() + static_cast<long>(best));
  }
  return worst;
}

struct CircleCase {
  double beta, Omega, xi, mu;
};
const CircleCase circles[] = {
    {0.5, 0.2, 1.0, 0.4},  // Fig. 5 left
    {0.5, 0.2, 0.02, 0.4}, // the benchmark's light damping
    {0.5, 0.7, 0.1, 0.3},  {1.0, 1.2, 0.05, 0.3},
    {1.0, 0.9, 0.0, 0.2}, // no viscous damping: friction alone damps the circle
};

TEST(CircleFloquet, MultipliersMeetTheClosedForm) {
  for (const CircleCase& c : circles) {
    SCOPED_TRACE(testing::Message()
                 << "beta " << c.beta << " Omega " << c.Omega << " xi " << c.xi << " mu " << c.mu);
    const auto ref = reference::circle_floquet(c.beta, c.Omega, c.xi, c.mu);
    ASSERT_TRUE(ref.exists);
    orbits::OrbitOptions o;
    o.rtol = 1e-13;
    const auto orb = orbits::periodic_orbit(circle_scene(c.beta, c.Omega, c.xi, c.mu), o);
    ASSERT_TRUE(orb.converged) << orb.message;
    EXPECT_TRUE(orb.differentiable) << orb.differentiable_reason;
    EXPECT_FALSE(orb.full_stop);
    EXPECT_NEAR(orb.max_radius, ref.radius, 1e-10);
    // Issue 15: all four to 1e-9. The error converges like rtol: 6.4e-9, 6.4e-10, 6.4e-11 at
    // rtol 1e-11, 1e-12 (the exact model's default), 1e-13 for xi = 0.02 (the complex pair
    // 0.41 +- 0.30 i over T = 31.4), <= 1.3e-13 for the others; at rtol 1e-13 here.
    const std::vector<std::complex<double>> r(ref.multipliers.begin(), ref.multipliers.end());
    EXPECT_LT(set_distance(r, orb.multipliers), 1e-9);
    // Liouville (where det M does not underflow): log det M = -(2 xi + mu_k/(A Omega)) T
    if (ref.log_determinant > -50.0) {
      const double det = to_eigen(orb.monodromy).determinant();
      // (measured <= 1.3e-12 relative)
      EXPECT_NEAR(std::log(det), ref.log_determinant, 1e-10 * std::abs(ref.log_determinant));
    }
    EXPECT_TRUE(orb.stable); // every circle of the scan is inside the unit circle
  }
}

TEST(CircleFloquet, TheClockwiseCircleOfFigure5HasTheSameMultipliers) {
  // phi_y = +pi/2: the mirror image of the counter-clockwise circle (y -> -y)
  const auto orb = orbits::periodic_orbit(repro_scene("fig5_left.toml"));
  ASSERT_TRUE(orb.converged);
  const auto ref = reference::circle_floquet(0.5, 0.2, 1.0, 0.4);
  const std::vector<std::complex<double>> r(ref.multipliers.begin(), ref.multipliers.end());
  EXPECT_LT(set_distance(r, orb.multipliers), 1e-9);
}

struct DhCase {
  double Omega, xi, mu_k, mu_s;
};
const DhCase den_hartog_cases[] = {
    {0.7, 0.5, 0.2, 0.2},  {1.0, 0.5, 0.3, 0.3}, {2.0, 0.1, 0.3, 0.3},   {0.5, 0.5, 0.1, 0.1},
    {3.0, 0.5, 0.5, 0.5},  {1.5, 1.0, 0.4, 0.4}, {1.0, 0.5, 0.53, 0.53}, // 0.53: near the boundary
    {1.5, 0.5, 0.3, 0.35},                                               // mu_s > mu_k
};

TEST(DenHartogFloquet, InLineBlockMeetsTheClosedForm) {
  for (const DhCase& c : den_hartog_cases) {
    SCOPED_TRACE(testing::Message() << "Omega " << c.Omega << " xi " << c.xi << " mu " << c.mu_k);
    const auto ref = reference::den_hartog_floquet({1.0, c.Omega, c.xi, c.mu_k, c.mu_s});
    ASSERT_TRUE(ref.exists);
    orbits::OrbitOptions o;
    o.warmup_periods = 5;
    o.transverse_sizes = {}; // the in-line block only
    const auto orb = orbits::periodic_orbit(line_scene(1.0, c.Omega, c.xi, c.mu_k, c.mu_s), o);
    ASSERT_TRUE(orb.converged) << orb.message;
    ASSERT_TRUE(orb.line);
    EXPECT_EQ(orb.stops_per_period, 0.0);
    const auto& b = orb.inline_block;
    const double det = b[0][0] * b[1][1] - b[0][1] * b[1][0];
    // Issue 15: det to 1e-9 (relative here: det spans 2e-5 ... 0.25). Measured <= 2.2e-14
    // relative, the multipliers <= 2e-16: the 1-D solver's slides are closed forms, so this
    // tests the saltation matrices and the event times at round-off. Asserted 1e-12.
    EXPECT_NEAR(det, ref.determinant, 1e-12 * ref.determinant);
    const std::vector<std::complex<double>> r(ref.multipliers.begin(), ref.multipliers.end());
    EXPECT_LT(set_distance(r, orb.inline_multipliers), 1e-13);
    EXPECT_FALSE(orb.differentiable); // a line orbit: the transverse block is not a derivative
  }
}

} // namespace
