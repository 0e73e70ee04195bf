// The sweep file reader: axes, grid order, and bad input named by file, key and what is allowed.
#include <gtest/gtest.h>

#include <cmath>

#include "coulomb2d/scene_file.hpp"
#include "coulomb2d/sweep/sweep_file.hpp"
#include "helpers.hpp"

namespace coulomb2d::sweep::test {
namespace {

// The message of the SceneError that parse_sweep throws on `text` (empty when none).
std::string refusal(const Scratch& d, const std::string& text, std::string* key = nullptr) {
  try {
    parse_sweep(text, d.dir() / "s.toml");
  } catch (const SceneError& e) {
    if (key) *key = e.key();
    return e.what();
  }
  return {};
}

TEST(SweepFile, AxesFromListsLinearAndLogRangesEndExactly) {
  Scratch d;
  d.write("base.toml", one_d_scene);
  const Sweep s = parse_sweep(R"(scene = "base.toml"
[[axis]]
key = "forcing.x.Omega"
from = 0.1
to = 0.7
count = 7
[[axis]]
keys = ["system.mu_k", "system.mu_s"]
from = 1e-3
to = 10
count = 5
scale = "log"
[[axis]]
key = "run.alpha"
values = [10, 1e3]
)",
                              d.dir() / "s.toml");
  ASSERT_EQ(s.axes.size(), 3u);
  EXPECT_EQ(s.size(), 7u * 5u * 2u);
  const auto& lin = s.axes[0].values;
  EXPECT_EQ(lin.front(), 0.1);
  EXPECT_EQ(lin.back(), 0.7);
  for (std::size_t i = 0; i < lin.size(); ++i)
    EXPECT_NEAR(lin[i], 0.1 + 0.1 * static_cast<double>(i), 1e-15);
  const auto& lg = s.axes[1].values;
  EXPECT_EQ(lg.front(), 1e-3);
  EXPECT_EQ(lg.back(), 10.0);
  for (std::size_t i = 1; i < lg.size(); ++i) EXPECT_NEAR(lg[i] / lg[i - 1], 10.0, 1e-13);
  EXPECT_EQ(s.axes[2].values, (std::vector<double>{10.0, 1000.0}));
  EXPECT_EQ(s.axes[1].keys, (std::vector<std::string>{"system.mu_k", "system.mu_s"}));
  EXPECT_EQ(s.base_name, d.dir() / "base.toml");
  EXPECT_EQ(s.base.system.mu_k, 0.3);
}

TEST(SweepFile, GridOrderIsRowMajorLastAxisFastest) {
  Scratch d;
  d.write("base.toml", one_d_scene);
  const Sweep s = parse_sweep(R"(scene = "base.toml"
[[axis]]
key = "forcing.x.Omega"
values = [0.5, 0.6, 0.7]
[[axis]]
key = "system.mu_k"
values = [0.1, 0.2]
)",
                              d.dir() / "s.toml");
  std::size_t index = 0;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 2; ++j, ++index) {
      EXPECT_EQ(s.position(index), (std::vector<std::size_t>{i, j}));
      EXPECT_EQ(s.values(index), (std::vector<double>{s.axes[0].values[i], s.axes[1].values[j]}));
    }
}

TEST(SweepFile, InlineSceneTableIsTheBase) {
  Scratch d;
  const Sweep s = parse_sweep(R"(what = "run"
[scene.system]
xi = 0.5
mu_k = 0.2
[scene.forcing.x]
beta = 1.0
Omega = 0.7
[scene.run]
model = "exact"
[[axis]]
key = "system.mu_k"
values = [0.1]
)",
                              d.dir() / "s.toml");
  EXPECT_EQ(s.base.system.mu_k, 0.2);
  EXPECT_EQ(s.base_name, d.dir() / "s.toml");
}

TEST(SweepFile, BadInputNamesTheFileTheKeyAndWhatIsAllowed) {
  Scratch d;
  d.write("base.toml", one_d_scene);
  const std::string head = "scene = \"base.toml\"\n";
  struct Case {
    std::string text, key, part;
  };
  const std::vector<Case> cases{
      {head + "[[axis]]\nkey = \"system.mu_kk\"\nvalues = [1]\n", "axis[0].key",
       "did you mean 'system.mu_k'?"},
      {head + "[[axis]]\nkey = \"title\"\nvalues = [1]\n", "axis[0].key",
       "not a sweepable scene key"},
      {head + "[[axis]]\nkey = \"system.mu_k\"\nvalues = [1]\nfrom = 0\n", "axis[0].values",
       "not both"},
      {head + "[[axis]]\nkey = \"system.mu_k\"\nfrom = 0\nto = 1\ncount = 0\n", "axis[0].count",
       "from 1 to 1000000"},
      {head + "[[axis]]\nkey = \"system.mu_k\"\nfrom = 0\nto = 1\ncount = 3\nscale = \"log\"\n",
       "axis[0].from", "log axis needs from > 0"},
      {head + "[[axis]]\nkey = \"system.mu_k\"\nfrom = 0\nto = 1\ncount = 3\nscale = \"lon\"\n",
       "axis[0].scale", "did you mean 'lin'?"},
      {head + "[[axis]]\nkey = \"system.mu_k\"\nvalues = [1, \"2\"]\n", "axis[0].values[1]",
       "wrong type (a string)"},
      {head + "[[axis]]\nkey = \"system.mu_k\"\nvalues = [1, nan]\n", "axis[0].values[1]",
       "must be finite"},
      {head + "[[axis]]\nkey = \"system.mu_k\"\nvalues = [1]\n[[axis]]\nkeys = [\"system.mu_s\", "
              "\"system.mu_k\"]\nvalues = [1]\n",
       "axis[1].keys[1]", "swept twice"},
      {head + "[[axis]]\nkey = \"system.mu_k\"\nvalues = [1]\n[[axis]]\nkey = \"forcing.y.phi\"\n"
              "values = [1]\n",
       "axis[1].key", "no forcing on forcing.y"},
      {head + "[[axis]]\nkey = \"forcing.phase_difference\"\nvalues = [1]\n", "axis[0].key",
       "needs single harmonics"},
      {head + "[[axis]]\nkey = \"forcing.x.harmonics[0].Omega\"\nvalues = [1]\n", "axis[0].key",
       "no term 0 in forcing.x.harmonics"},
      {head + "[[axis]]\nkey = \"system.xi_x\"\nvalues = [1]\n", "axis[0].key",
       "the base scene gives system.xi"},
      {head + "what = \"orbit\"\n[[axis]]\nkey = \"system.mu_k\"\nvalues = [1]\n[map]\n"
              "fields = [\"steady\"]\n",
       "map.fields[0]", "not a summary field"}, // an orbit has no steady flag
      {head + "what = \"runs\"\n[[axis]]\nkey = \"system.mu_k\"\nvalues = [1]\n", "what",
       "must be \"run\" or \"orbit\""},
      {head + "axes = 1\n", "axes", "did you mean 'axis'?"},
      {head, "axis", "missing"},
      {"[[axis]]\nkey = \"system.mu_k\"\nvalues = [1]\n", "scene", "missing"},
      {"scene = \"nope.toml\"\n[[axis]]\nkey = \"system.mu_k\"\nvalues = [1]\n", "scene",
       "cannot read the scene file"},
      {head + "[[axis]]\nkey = \"system.mu_k\"\nfrom = 0\nto = 1\ncount = 1000000\n[[axis]]\n"
              "key = \"system.xi\"\nfrom = 0\nto = 1\ncount = 1000\n",
       "axis", "more than 100000000 points"},
      {head + "[[axis]]\nkey = \"system.mu_k\"\nvalues = [1]\n[map]\nrefine = 0.7\n", "map.refine",
       "[0, 0.5)"},
      // The inline scene's own rules, named in the sweep file: scene.system.mu_k, its line.
      {"[scene.system]\nmu_k = -1\n[[axis]]\nkey = \"system.xi\"\nvalues = [1]\n",
       "scene.system.mu_k", "s.toml:2:8: scene.system.mu_k = -1: must be a finite number >= 0"},
      // Hostile text: refused before the TOML library sees it, not a crash.
      {"a" + std::string(20000, '.') + "a = 1\n", "(syntax)", "more than 64 dotted segments"},
      {"x = 1 # ok \xc3\xa9\ny = \xc3\xa9\n", "(syntax)", "s.toml:2:5: (syntax): not valid TOML"},
      {"mu = 0.4\"\xc3\xbc\"\n", "(syntax)", "a quote where no string"},
      {"x = " + std::string(100, '[') + std::string(100, ']') + "\n", "(syntax)",
       "nested deeper than 64"},
  };
  for (const Case& c : cases) {
    std::string key;
    const std::string m = refusal(d, c.text, &key);
    EXPECT_EQ(key, c.key) << c.text << "\n -> " << m;
    EXPECT_NE(m.find(c.part), std::string::npos) << c.text << "\n -> " << m;
    EXPECT_EQ(m.rfind((d.dir() / "s.toml").string(), 0), 0u) << m; // starts with the file
  }
}

TEST(SweepFile, TheBaseSceneFileKeepsItsOwnMessages) {
  Scratch d;
  d.write("base.toml", "[system]\nmu_k = 0.3\nmu_s = 0.1\n");
  try {
    parse_sweep("scene = \"base.toml\"\n[[axis]]\nkey = \"system.xi\"\nvalues = [1]\n",
                d.dir() / "s.toml");
    FAIL() << "accepted an invalid base scene";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.key(), "system.mu_s");
    EXPECT_EQ(std::string(e.what()).rfind((d.dir() / "base.toml").string() + ":3:8:", 0), 0u)
        << e.what();
  }
}

TEST(SweepFile, ValidTomlWithQuotesCommentsAndMultilineArraysPassesTheGuard) {
  Scratch d;
  d.write("base.toml", one_d_scene);
  const Sweep s = parse_sweep(R"(# a comment with "quotes" and 'apostrophes' and [brackets]
title = 'a "title" # not a comment'
"scene" = "base.toml"
[[axis]]
keys = [ "forcing.x.Omega", # moved
         'forcing.x.beta' ]
values = [
  0.5, # first
  0.75,
]
[ map ]
fields = ["stick_fraction"]
)",
                              d.dir() / "s.toml");
  EXPECT_EQ(s.title, "a \"title\" # not a comment");
  EXPECT_EQ(s.axes[0].values, (std::vector<double>{0.5, 0.75}));
  ASSERT_TRUE(s.map.has_value());
  EXPECT_EQ(s.map->fields, (std::vector<std::string>{"stick_fraction"}));
}

} // namespace
} // namespace coulomb2d::sweep::test
