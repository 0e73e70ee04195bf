// Free decay from rest: the recursion of docs/physics.md against RK4 half-swings.
#include "coulomb2d/reference/free_decay.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "rk4.hpp"

namespace cr = coulomb2d::reference;
using cr::test::Slide1d;

TEST(FreeDecay, MatchesRk4HalfSwings) {
  // Each half-swing integrated by RK4 (dt = 1e-3, error ~1e-12 per swing) from rest to the next
  // zero of x' (Newton landing): extremes agree to 1e-9, the half-swing time is pi/omega_d.
  for (const auto& [x0, xi, mu_k, mu_s] :
       {std::array<double, 4>{5.0, 0.1, 0.3, 0.4}, std::array<double, 4>{-3.0, 0.5, 0.1, 0.1},
        std::array<double, 4>{2.0, 1.5, 0.05, 0.3}, std::array<double, 4>{0.5, 0.2, 0.3, 0.45}}) {
    const auto ext = cr::free_decay_extremes(x0, xi, mu_k, mu_s);
    ASSERT_GE(ext.size(), 2u);
    for (std::size_t n = 0; n + 1 < ext.size(); ++n) {
      const double sigma = ext[n] > 0 ? -1.0 : 1.0; // sliding towards the origin
      const Slide1d s{0.0, 1.0, xi, mu_k, sigma, 0.0};
      const auto stop = s.to_next_stop({ext[n], 0.0}, 1e-3, 100.0);
      EXPECT_NEAR(stop[1], ext[n + 1], 1e-9) << "x0=" << x0 << " n=" << n;
      EXPECT_NEAR(stop[0], cr::free_decay_half_period(xi), 1e-9);
      EXPECT_GT(std::abs(ext[n]), mu_s) << "it only moves from beyond mu_s";
    }
    EXPECT_LE(std::abs(ext.back()), mu_s) << "it stays at the last";
  }
}

TEST(FreeDecay, UndampedLosesTwoMuPerSwing) {
  // xi = 0: q = 1, |x_{n+1}| = |x_n| - 2 mu_k (the classical linear decay); exact arithmetic on
  // multiples of 0.25 except the last: 1e-15.
  const auto ext = cr::free_decay_extremes(3.0, 0.0, 0.25, 0.25);
  ASSERT_EQ(ext.size(), 7u); // 3, -2.5, 2, -1.5, 1, -0.5, 0 (|0| <= mu_s)
  for (std::size_t n = 0; n < ext.size(); ++n)
    EXPECT_NEAR(ext[n], (n % 2 ? -1 : 1) * (3.0 - 0.5 * static_cast<double>(n)), 1e-15);
}

TEST(FreeDecay, StaysWhenBelowStaticFriction) {
  EXPECT_EQ(cr::free_decay_extremes(0.3, 0.1, 0.2, 0.3), std::vector<double>{0.3});
  // Stops on the same side when (|x| - mu_k) q < mu_k: x1 = mu_k - (x0 - mu_k) q > 0.
  const auto ext = cr::free_decay_extremes(0.5, 0.2, 0.3, 0.45);
  ASSERT_EQ(ext.size(), 2u);
  EXPECT_GT(ext[1], 0.0);
  EXPECT_LT(ext[1], 0.3);
}

TEST(FreeDecay, OverdampedCreepsToKineticEquilibrium) {
  const auto ext = cr::free_decay_extremes(-2.0, 2.5, 0.1, 0.2);
  EXPECT_EQ(ext, (std::vector<double>{-2.0, -0.1}));
  EXPECT_TRUE(std::isinf(cr::free_decay_half_period(2.0)));
}
