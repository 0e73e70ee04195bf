// Regime maps: the regime of a point, and the bisection of cell edges: brackets as narrow as
// asked, each end in the regime it claims (re-run independently), the same for any thread count.
#include <gtest/gtest.h>

#include <cmath>

#include "coulomb2d/sweep/regime_map.hpp"
#include "helpers.hpp"

namespace coulomb2d::sweep::test {
namespace {

PointResult with(const std::string& status, nlohmann::json summary) {
  return PointResult{status, "",
                     summary.is_null() ? std::nullopt : std::optional<nlohmann::json>(summary)};
}

TEST(RegimeMap, RegimeOfAPoint) {
  EXPECT_EQ(regime(with("step_budget", {{"stick_fraction", 0}, {"stops_per_period", 0}})),
            regime_failed);
  EXPECT_EQ(regime(with("invalid", nullptr)), regime_failed);
  EXPECT_EQ(regime(with("finished",
                        {{"stick_fraction", 1.0}, {"steady", true}, {"stops_per_period", 0}})),
            regime_rest);
  EXPECT_EQ(regime(with("finished",
                        {{"stick_fraction", 0.2}, {"steady", false}, {"stops_per_period", 2}})),
            regime_not_steady);
  EXPECT_EQ(regime(with("finished",
                        {{"stick_fraction", 0.2}, {"steady", true}, {"stops_per_period", 4.0}})),
            4);
  EXPECT_EQ(regime(with("finished",
                        {{"stick_fraction", 0.0}, {"steady", true}, {"stops_per_period", 0.0}})),
            0);
  EXPECT_EQ(regime_name(0), "non-stop");
  EXPECT_EQ(regime_name(2), "2 stops");
  EXPECT_EQ(regime_name(regime_rest), "rest");
}

Sweep small_map(const Scratch& d) {
  std::string base = one_d_scene;
  base.replace(base.find("periods = 6"), 11, "periods = 40");
  d.write("base.toml", base);
  return parse_sweep(R"(scene = "base.toml"
[[axis]]
key = "forcing.x.Omega"
values = [0.7, 1.0]
[[axis]]
keys = ["system.mu_k", "system.mu_s"]
values = [0.3, 0.6, 0.9, 1.1]
[map]
refine = 1e-9
)",
                     d.dir() / "m.toml");
}

TEST(RegimeMap, EdgesAreBisectedToTheirRegimesAndToTheAskedWidth) {
  Scratch d;
  const Sweep s = small_map(d);
  const RegimeMap m = compute_map(s, *s.map, 2);
  ASSERT_EQ(m.regimes.size(), 8u);
  // Columns Omega 0.7 and 1: non-stop at 0.3, two stops at 0.6 and 0.9, rest at 1.1.
  EXPECT_EQ(m.regimes, (std::vector<int>{0, 2, 2, regime_rest, 0, 2, 2, regime_rest}));
  ASSERT_EQ(m.boundary.size(), 4u); // two per column; the rows agree across Omega
  const double span = 1.1 - 0.3;
  std::size_t runs = 0;
  for (const BoundaryPoint& p : m.boundary) {
    EXPECT_EQ(p.axis, 1u);
    EXPECT_FALSE(p.unresolved) << p.why;
    EXPECT_FALSE(p.third_regime);
    EXPECT_LE(std::abs(p.hi - p.lo), 1e-9 * span);
    EXPECT_GT(std::abs(p.hi - p.lo), 0.25e-9 * span); // no more bisections than asked
    // Each end of the bracket, run again on its own, is in the regime the bracket claims.
    EXPECT_EQ(regime(evaluate(s, {p.fixed, p.lo})), p.regime_lo);
    EXPECT_EQ(regime(evaluate(s, {p.fixed, p.hi})), p.regime_hi);
    runs += static_cast<std::size_t>(p.evaluations);
    if (p.regime_hi == regime_rest) { // closed form: the mass starts iff beta > mu_s
      EXPECT_LE(p.lo, 1.0);
      EXPECT_GE(p.hi, 1.0);
    }
  }
  EXPECT_EQ(runs, m.refinement_runs);
  // The same map on one thread: the same numbers.
  const RegimeMap one = compute_map(s, *s.map, 1);
  ASSERT_EQ(one.boundary.size(), m.boundary.size());
  for (std::size_t k = 0; k < m.boundary.size(); ++k) {
    EXPECT_EQ(one.boundary[k].lo, m.boundary[k].lo);
    EXPECT_EQ(one.boundary[k].hi, m.boundary[k].hi);
  }
}

TEST(RegimeMap, AMapHasTwoAxes) {
  Scratch d;
  d.write("base.toml", one_d_scene);
  const Sweep s =
      parse_sweep("scene = \"base.toml\"\n[[axis]]\nkey = \"system.mu_k\"\nvalues = [0.1, 0.2]\n",
                  d.dir() / "m.toml");
  EXPECT_THROW(compute_map(s, MapSettings{}), std::invalid_argument);
}

} // namespace
} // namespace coulomb2d::sweep::test
