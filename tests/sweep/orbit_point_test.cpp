// what = "orbit": a point is the orbit solver's orbit of the point's scene, its row the numbers
// and booleans of `coulomb2d orbit --json`; the orbit against the closed form where there is one;
// an orbit that does not converge is a failed row that says so.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "coulomb2d/reference/den_hartog.hpp"
#include "coulomb2d/sweep/point.hpp"
#include "coulomb2d/sweep/regime_map.hpp"
#include "coulomb2d/sweep/rows.hpp"
#include "helpers.hpp"

namespace coulomb2d::sweep::test {
namespace {

void numeric_fields(const nlohmann::json& j, const std::string& prefix,
                    std::set<std::string>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string name = prefix + it.key();
    if (it->is_object())
      numeric_fields(*it, name + ".", out);
    else if (it->is_number() || it->is_boolean() || it->is_null())
      out.insert(name);
  }
}

TEST(SweepOrbit, FieldsAreEveryNumberAndBooleanOfTheOrbitJson) {
  for (const char* base : {one_d_scene, two_d_scene}) {
    Scratch d;
    d.write("base.toml", base);
    const Sweep s = parse_sweep("scene = \"base.toml\"\nwhat = \"orbit\"\n[[axis]]\nkey = "
                                "\"system.mu_k\"\nvalues = [0.3]\n",
                                d.dir() / "s.toml");
    const PointResult p = evaluate(s, s.values(0));
    ASSERT_EQ(p.status, "finished") << p.message;
    ASSERT_TRUE(p.summary);
    std::set<std::string> want;
    numeric_fields(*p.summary, "", want);
    std::set<std::string> got(orbit_fields().begin(), orbit_fields().end());
    if (!p.summary->contains("line")) got.erase("line.transverse_continuous");
    EXPECT_EQ(got, want);
    const auto cols = columns(s);
    EXPECT_EQ(cols.back(), orbit_fields().back());
  }
}

TEST(SweepOrbit, DenHartogsAmplitudeAcrossOmega) {
  Scratch d;
  d.write("base.toml", one_d_scene);
  const Sweep s = parse_sweep("scene = \"base.toml\"\nwhat = \"orbit\"\n[[axis]]\nkey = "
                              "\"forcing.x.Omega\"\nvalues = [0.8, 1.2, 2.0]\n",
                              d.dir() / "s.toml");
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Row row = evaluate_row(s, i);
    const PointResult p = evaluate(s, s.values(i));
    ASSERT_EQ(p.status, "finished") << p.message;
    reference::OscillatorParameters op;
    op.beta = 1.0;
    op.Omega = s.values(i)[0];
    op.xi = 0.5;
    op.mu_k = op.mu_s = 0.3;
    const auto dh = reference::den_hartog(op);
    ASSERT_TRUE(dh.exists);
    // the orbit solver's Newton residual is ~1e-12 (rtol): the amplitude to the same order
    EXPECT_NEAR(summary_field(*p.summary, "max_abs_x").get<double>(), dh.amplitude, 1e-10);
    EXPECT_NE(row.json.find("\"stable\":true"), std::string::npos) << row.json;
    EXPECT_EQ(regime(p), 0); // non-stop
  }
}

TEST(SweepOrbit, AnOrbitThatDoesNotConvergeIsAFailedRow) {
  Scratch d;
  // no damping at resonance below Den Hartog's pi/4: the amplitude grows without bound, there
  // is no periodic orbit for Newton to find
  d.write("base.toml", R"(title = "unbounded"
[system]
xi = 0.0
mu_k = 0.1
mu_s = 0.1
[forcing.x]
beta = 1.0
Omega = 1.0
[run]
model = "exact"
)");
  const Sweep s = parse_sweep("scene = \"base.toml\"\nwhat = \"orbit\"\n[[axis]]\nkey = "
                              "\"system.mu_k\"\nvalues = [0.1]\n",
                              d.dir() / "s.toml");
  const PointResult p = evaluate(s, s.values(0));
  // periodic_orbit's divergence guard (orbits/src/periodic_orbit.cpp) stops Newton's runaway
  // iterates and says so: not converged, never an orbit
  EXPECT_EQ(p.status, "not_converged");
  EXPECT_NE(p.message.find("Newton diverged"), std::string::npos) << p.message;
  EXPECT_EQ(regime(p), regime_failed);
  const Row row = evaluate_row(s, 0);
  EXPECT_NE(row.json.find("\"status\":\"not_converged\""), std::string::npos) << row.json;
  EXPECT_NE(row.json.find("\"converged\":false"), std::string::npos) << row.json;
}

} // namespace
} // namespace coulomb2d::sweep::test
