// Den Hartog's boundary: the values of docs/physics.md, the undamped closed form, continuity in xi.
#include "coulomb2d/reference/den_hartog_boundary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace cr = coulomb2d::reference;
constexpr double pi = std::numbers::pi;

TEST(Boundary, ValuesQuotedInPhysicsNotes) {
  // docs/physics.md quotes 4 digits; measured 0.414245506 and 0.536653784.
  EXPECT_NEAR(cr::den_hartog_boundary(0.7, 0.5), 0.4142, 1e-4);
  EXPECT_NEAR(cr::den_hartog_boundary(1.0, 0.5), 0.5367, 1e-4);
}

TEST(Boundary, IsTheEdgeOfExistence) {
  // The bisection brackets the step of `exists` to one ulp; 1e-9 relative is far outside it.
  for (const double xi : {0.0, 0.1, 0.5, 1.0, 2.5})
    for (const double Omega : {0.45, 0.7, 1.3, 2.5}) {
      const double r = cr::den_hartog_boundary(Omega, xi);
      EXPECT_TRUE(cr::den_hartog({1.0, Omega, xi, r * (1 - 1e-9), r * (1 - 1e-9)}).exists);
      EXPECT_FALSE(cr::den_hartog({1.0, Omega, xi, r * (1 + 1e-9), r * (1 + 1e-9)}).exists);
    }
}

TEST(Boundary, UndampedClosedForm) {
  // xi = 0 and Omega >= 1/2: the boundary is the turning-point condition X0 Omega^2 = mu, i.e.
  // r = Omega^2 |V| / sqrt(1 + U^2 Omega^4). Both evaluate the same root to round-off in the
  // turning force (~1e-15): 1e-10.
  for (const double Omega : {0.5, 0.6, 0.8, 0.9, 0.99, 1.01, 1.2, 1.5, 2.0, 3.0}) {
    const cr::BoundaryPoint b = cr::den_hartog_boundary_point(Omega, 0.0);
    EXPECT_NEAR(b.mu_over_beta, cr::undamped_turning_point_boundary(Omega), 1e-10) << Omega;
    EXPECT_TRUE(b.turning_point_fails_above) << Omega;
  }
  // Below 1/2 a stop inside the half-period comes first: the boundary lies below that bound.
  for (const double Omega : {0.3, 0.4}) {
    const cr::BoundaryPoint b = cr::den_hartog_boundary_point(Omega, 0.0);
    EXPECT_LT(b.mu_over_beta, cr::undamped_turning_point_boundary(Omega) - 1e-3) << Omega;
    EXPECT_FALSE(b.turning_point_fails_above) << Omega;
  }
  // Limits of the closed form: pi/4 at resonance, 1/sqrt(1 + pi^2/4) as Omega -> infinity
  // (the correction is O(1/Omega^2): 1e-3 at Omega = 100).
  EXPECT_NEAR(cr::undamped_turning_point_boundary(1 + 1e-7), pi / 4, 1e-6);
  EXPECT_NEAR(cr::undamped_turning_point_boundary(100.0), 1 / std::sqrt(1 + pi * pi / 4), 1e-3);
  EXPECT_NEAR(cr::den_hartog_boundary(1 + 1e-6, 0.0), pi / 4, 1e-5);
  EXPECT_DOUBLE_EQ(cr::den_hartog_boundary(1.0, 0.0), pi / 4); // the limit, by definition
  // Omega = 1/5: Phi(h) = -I, no non-stop motion for any mu > 0 (in double, D ~ 1e-32 leaves
  // r ~ 1e-17).
  EXPECT_LT(cr::den_hartog_boundary(0.2, 0.0), 1e-12);
}

TEST(Boundary, ContinuousInXi) {
  // dr/dxi is O(1) (the chart moves by < 0.1 from xi = 0 to 0.1): xi = 1e-6 moves r by < 1e-5.
  for (const double Omega : {0.3, 0.45, 0.7, 0.95, 1.0, 1.05, 1.5, 3.0})
    EXPECT_NEAR(cr::den_hartog_boundary(Omega, 1e-6), cr::den_hartog_boundary(Omega, 0.0), 1e-5)
        << Omega;
}

TEST(Boundary, Chart) {
  const auto rows = cr::den_hartog_chart();
  ASSERT_EQ(rows.size(), 57u * 4u);
  EXPECT_DOUBLE_EQ(rows.front().Omega, 0.2);
  EXPECT_NEAR(rows.back().Omega, 3.0, 1e-12);
  EXPECT_EQ(rows.back().xi, 1.0);
  for (const auto& row : rows) {
    EXPECT_GE(row.mu_over_beta, 0.0);
    EXPECT_LT(row.mu_over_beta, 1.0);
  }
}
