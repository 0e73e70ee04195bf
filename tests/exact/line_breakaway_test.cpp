// The breakaway on the line of a collinear scene (exact::LineBreakaway, used by the 1-D analytic
// solver): where G(t) = d . F(t) is one harmonic its closed form (acos and a Newton step) gives the
// times of the general sampled search exact::find_breakaway to 1e-12; any other forcing takes
// find_breakaway itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "coulomb2d/exact_model.hpp"
#include "coulomb2d/solve.hpp"
#include "helpers.hpp"

namespace coulomb2d {
namespace {

Scene line_scene(std::vector<Harmonic> x, std::vector<Harmonic> y) {
  Scene s = test::exact_scene(0.5, 0.4, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
  s.forcing.x = AxisForcing(std::move(x));
  s.forcing.y = AxisForcing(std::move(y));
  return s;
}

struct Counts {
  int found = 0, stuck = 0;
  double worst = 0.0; // max |t_closed_form - t_sampled|
};

// Both paths from every (z_s, mu_s, t0) of a small grid; returns how many found a breakaway.
Counts compare(const Scene& s, bool closed_form_expected) {
  const auto d = collinear_direction(s);
  EXPECT_TRUE(d.has_value());
  if (!d) return {};
  const exact::LineBreakaway breakaway(s.forcing, *d);
  EXPECT_EQ(breakaway.harmonic(), closed_form_expected);
  const double h = exact::output_step(s);
  Counts n;
  for (double z_s : {0.0, 0.35, -0.6, 1.3})
    for (double mu_s : {0.2, 0.5, 1.1})
      for (double t0 : {0.0, 3.1, 41.7}) {
        const double t1 = t0 + 30.0;
        std::int64_t calls_a = 0, calls_b = 0;
        const auto a = breakaway(z_s, mu_s, t0, t1, h, calls_a);
        const auto b = exact::find_breakaway(s.forcing, z_s * *d, mu_s, t0, t1, h, calls_b);
        EXPECT_EQ(a.closed_form, closed_form_expected) << "z_s " << z_s << " mu_s " << mu_s;
        EXPECT_EQ(a.t.has_value(), b.has_value())
            << "z_s " << z_s << " mu_s " << mu_s << " t0 " << t0 << ": " << (a.t ? *a.t : -1.0)
            << " vs " << (b ? *b : -1.0);
        if (!a.t || !b) {
          ++n.stuck;
          continue;
        }
        ++n.found;
        EXPECT_GT(*a.t, t0);
        EXPECT_LE(*a.t, t1);
        n.worst = std::max(n.worst, std::abs(*a.t - *b));
        if (closed_form_expected)
          EXPECT_NEAR(*a.t, *b, 1e-12) << "z_s " << z_s << " mu_s " << mu_s << " t0 " << t0;
        else
          EXPECT_EQ(*a.t, *b); // the same search
      }
  return n;
}

TEST(LineBreakaway, ClosedFormAgreesWithTheSampledSearch) {
  // one axis, a phase
  const Counts a = compare(line_scene({{1.0, 0.7, 0.3}}, {}), true);
  // Fig. 4: both axes at Omega 0.7 (combined into one harmonic on the line)
  const Counts b = compare(line_scene({{0.4, 0.7, 0.0}}, {{0.2, 0.7, 0.0}}), true);
  // a negative Omega (cos(-W t + p) = cos(W t - p)) and axes in anti-phase, faster than the
  // natural frequency
  const Counts c = compare(line_scene({{1.2, -1.3, 0.5}}, {{-1.6, 1.3, -0.5}}), true);
  // two terms of one frequency on one axis, Omega 3
  const Counts e = compare(line_scene({{0.9, 3.0, 0.2}, {0.5, 3.0, -1.1}}, {}), true);
  std::printf("[line-breakaway] closed form: %d + %d + %d + %d breakaways, %d + %d + %d + %d stuck;"
              " max |t - t_sampled| = %.2e\n",
              a.found, b.found, c.found, e.found, a.stuck, b.stuck, c.stuck, e.stuck,
              std::max({a.worst, b.worst, c.worst, e.worst}));
  EXPECT_GE(a.found + b.found + c.found + e.found, 40);
  EXPECT_GE(a.stuck + b.stuck + c.stuck + e.stuck, 10);
}

TEST(LineBreakaway, OtherForcingTakesTheSampledSearch) {
  // several frequencies
  const Counts a = compare(line_scene({{1.0, 0.7, 0.0}, {0.5, 2.1, 0.3}}, {}), false);
  // a constant term and one harmonic
  const Counts b = compare(line_scene({{0.3, 0.0, 0.0}, {1.0, 0.7, 0.4}}, {}), false);
  EXPECT_GE(a.found + b.found, 20);
}

TEST(LineBreakaway, TangentLevelTakesTheSampledSearch) {
  // beta = mu_s from rest at the origin: |G - z_s| touches mu_s and never exceeds it; the closed
  // form leaves the touch to find_breakaway's margin (no breakaway)
  const Scene s = line_scene({{0.4, 0.7, 0.0}}, {});
  const exact::LineBreakaway breakaway(s.forcing, {1.0, 0.0});
  std::int64_t calls = 0;
  const auto r = breakaway(0.0, 0.4, 0.0, 50.0, exact::output_step(s), calls);
  EXPECT_FALSE(r.closed_form);
  EXPECT_FALSE(r.t.has_value());
}

} // namespace
} // namespace coulomb2d
