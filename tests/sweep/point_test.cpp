// A sweep point: the base scene with the axis values, read by the scene reader bit for bit, and
// run as `coulomb2d run --json` runs it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <map>

#include "coulomb2d/output.hpp"
#include "coulomb2d/scene_file.hpp"
#include "coulomb2d/solve.hpp"
#include "coulomb2d/sweep/point.hpp"
#include "helpers.hpp"

namespace coulomb2d::sweep::test {
namespace {

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

Sweep one_axis(const Scratch& d, const std::string& base, const std::string& key,
               const std::string& values) {
  d.write("base.toml", base);
  return parse_sweep("scene = \"base.toml\"\n[[axis]]\nkey = \"" + key + "\"\nvalues = [" + values +
                         "]\n",
                     d.dir() / "s.toml");
}

TEST(SweepPoint, ValuesReachTheSceneBitForBit) {
  Scratch d;
  // Doubles whose shortest text is long, tiny and huge ones, negative zero.
  const std::vector<double> v{
      0.1 + 0.2, 1.0 / 3.0,         0.7000000000000001, 5e-324, 1e-300, 9.999999999999999e11,
      -0.0,      123456.78901234567};
  std::string list;
  for (double x : v) {
    std::string t = number_text(x);
    if (t.find_first_of(".e") == std::string::npos) t += ".0"; // a TOML float, not an integer
    list += (list.empty() ? "" : ", ") + t;
  }
  const Sweep s = one_axis(d, one_d_scene, "start.x", list);
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Scene sc = point_scene(s, s.values(i));
    EXPECT_TRUE(same_bits(sc.start[ix], v[i])) << number_text(v[i]);
  }
}

// Every sweepable key lands on its own field of the Scene (and on no other).
TEST(SweepPoint, EverySweepableKeySetsItsSceneField) {
  const char* base = R"([system]
xi = 0.5
mu_k = 0.3
mu_s = 0.4
[forcing.x]
beta = 1.0
Omega = 0.7
phi = 0.25
[forcing.y]
beta = 0.5
Omega = 0.7
[run]
model = "exact"
)";
  const char* base_axes = "[system]\nxi_x = 0.5\nxi_y = 0.6\nmu_k = 0.3\n";
  using Get = std::function<double(const Scene&)>;
  const auto h = [](int axis, double Harmonic::*f) {
    return [axis, f](const Scene& s) {
      return (axis == 0 ? s.forcing.x : s.forcing.y).harmonics().at(0).*f;
    };
  };
  // key -> (value to set, the field it must set)
  const std::map<std::string, std::pair<double, Get>> fields{
      {"system.xi", {0.7, [](const Scene& s) { return s.system.xi_y; }}},
      {"system.xi_x", {0.8, [](const Scene& s) { return s.system.xi_x; }}},
      {"system.xi_y", {0.9, [](const Scene& s) { return s.system.xi_y; }}},
      {"system.mu_s", {0.45, [](const Scene& s) { return s.system.mu_s; }}},
      {"system.mu_k", {0.35, [](const Scene& s) { return s.system.mu_k; }}},
      {"forcing.x.beta", {1.5, h(0, &Harmonic::beta)}},
      {"forcing.x.Omega", {0.35, h(0, &Harmonic::Omega)}},
      {"forcing.x.phi", {0.125, h(0, &Harmonic::phi)}},
      {"forcing.y.beta", {0.75, h(1, &Harmonic::beta)}},
      {"forcing.y.Omega", {1.4, h(1, &Harmonic::Omega)}},
      {"forcing.y.phi", {0.5, h(1, &Harmonic::phi)}},
      // phi_y = phi_x + value = 0.25 + 1.25
      {"forcing.phase_difference", {1.25, h(1, &Harmonic::phi)}},
      {"start.x", {0.1, [](const Scene& s) { return s.start[ix]; }}},
      {"start.y", {0.2, [](const Scene& s) { return s.start[iy]; }}},
      {"start.vx", {0.3, [](const Scene& s) { return s.start[ivx]; }}},
      {"start.vy", {0.4, [](const Scene& s) { return s.start[ivy]; }}},
      {"run.alpha", {77.0, [](const Scene& s) { return s.run.alpha; }}},
      {"run.periods", {7.0, [](const Scene& s) { return s.run.periods; }}},
      {"run.period", {9.0, [](const Scene& s) { return *s.run.period; }}},
      {"run.duration", {50.0, [](const Scene& s) { return *s.run.duration; }}},
      {"run.rtol", {1e-7, [](const Scene& s) { return *s.run.rtol; }}},
      {"run.atol", {1e-9, [](const Scene& s) { return *s.run.atol; }}},
      {"run.dt", {0.01, [](const Scene& s) { return s.run.dt; }}},
      {"run.theta", {0.75, [](const Scene& s) { return s.run.theta; }}},
      {"run.stick_speed", {0.01, [](const Scene& s) { return s.run.stick_speed; }}},
      {"run.stick_min_duration", {0.02, [](const Scene& s) { return s.run.stick_min_duration; }}},
  };
  for (const std::string& key : sweepable_keys()) {
    const auto it = fields.find(key);
    ASSERT_NE(it, fields.end()) << key << ": a sweepable key without a test of its field";
    Scratch d;
    const bool axes = key == "system.xi_x" || key == "system.xi_y";
    const Sweep s = one_axis(d, axes ? base_axes : base, key, number_text(it->second.first));
    const Scene sc = point_scene(s, s.values(0));
    const double want = key == "forcing.phase_difference" ? 0.25 + 1.25 : it->second.first;
    EXPECT_EQ(it->second.second(sc), want) << key;
    if (key == "system.xi") {
      EXPECT_EQ(sc.system.xi_x, want);
    }
    if (key != "system.mu_k") {
      EXPECT_EQ(sc.system.mu_k, 0.3) << key;
    }
  }
}

TEST(SweepPoint, HarmonicsTermsAndKeysMovedTogether) {
  Scratch d;
  d.write("base.toml", R"([system]
mu_k = 0.1
[forcing.x]
harmonics = [{ beta = 0.4, Omega = 0.3 }, { beta = 0.1, Omega = 0.9 }]
[run]
model = "exact"
)");
  const Sweep s = parse_sweep(R"(scene = "base.toml"
[[axis]]
keys = ["forcing.x.harmonics[1].Omega", "forcing.x.harmonics[0].phi"]
values = [0.6]
)",
                              d.dir() / "s.toml");
  const Scene sc = point_scene(s, s.values(0));
  EXPECT_EQ(sc.forcing.x.harmonics().at(1).Omega, 0.6);
  EXPECT_EQ(sc.forcing.x.harmonics().at(0).phi, 0.6);
  EXPECT_EQ(sc.forcing.x.harmonics().at(0).Omega, 0.3);
}

TEST(SweepPoint, RelativeSeriesPathsResolveAsInTheBaseScene) {
  Scratch d;
  fs::create_directories(d.dir() / "scenes");
  d.write("scenes/F.csv", "t,F\n0,0\n100,1\n");
  d.write("scenes/base.toml", R"([system]
mu_k = 0.1
[forcing.x]
series = "F.csv"
[run]
model = "exact"
duration = 10
)");
  const Sweep s =
      parse_sweep("scene = \"scenes/base.toml\"\n[[axis]]\nkey = \"system.mu_k\"\nvalues = [0.2]\n",
                  d.dir() / "s.toml");
  const Scene sc = point_scene(s, s.values(0));
  ASSERT_NE(sc.forcing.x.series(), nullptr);
  EXPECT_EQ(sc.forcing.x.series()->end(), 100.0);
}

TEST(SweepPoint, AValueTheSceneRulesRefuseIsAnInvalidPointWithTheReadersMessage) {
  Scratch d;
  const Sweep s = one_axis(d, one_d_scene, "system.mu_k", "0.2, 0.5, -1");
  EXPECT_EQ(evaluate(s, s.values(0)).status, "finished");
  const PointResult above = evaluate(s, s.values(1));
  EXPECT_EQ(above.status, "invalid");
  EXPECT_EQ(above.message.rfind("system.mu_s = 0.3: must be a finite number >= mu_k (0.5)", 0), 0u)
      << above.message;
  EXPECT_FALSE(above.summary.has_value());
  const PointResult negative = evaluate(s, s.values(2));
  EXPECT_EQ(negative.message.rfind("system.mu_k = -1: must be a finite number >= 0", 0), 0u)
      << negative.message;
}

// A point's summary is `coulomb2d run --json`'s for the same scene written as a file: the scene
// reader and the run command's recording window, field for field.
TEST(SweepPoint, APointIsTheRunOfTheSameSceneFile) {
  Scratch d;
  const Sweep s = one_axis(d, two_d_scene, "system.mu_k", "0.25");
  const PointResult p = evaluate(s, s.values(0));
  ASSERT_EQ(p.status, "finished") << p.message;
  std::string text = two_d_scene;
  text.replace(text.find("mu_k = 0.3"), 10, "mu_k = 0.25");
  const Scene scene = read_scene(d.write("same.toml", text));
  SolveOptions o;
  const double T = *statistics_period(scene);
  o.record_from = run_duration(scene) - 2 * T;
  const Solution sol = solve(scene, o);
  nlohmann::json want = summary_json(scene, sol, analyse(scene, sol), false);
  nlohmann::json got = *p.summary;
  for (auto* j : {&want, &got}) j->erase("scene"); // the file names differ
  EXPECT_EQ(got, want);
}

} // namespace
} // namespace coulomb2d::sweep::test
