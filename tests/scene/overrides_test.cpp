// Overrides (command-line flags, keyword arguments) go into the scene before it is validated:
// the scene is checked once, with them, and a message about an overridden key names what set it.
#include <gtest/gtest.h>

#include <string>

#include "coulomb2d/scene_file.hpp"

namespace c2 = coulomb2d;

namespace {

const std::string incommensurate = "[system]\nmu_k = 0.1\n[forcing.x]\nbeta = 1\nOmega = 1\n"
                                   "[forcing.y]\nbeta = 1\nOmega = 1.4142135623730951\n";

c2::SceneOverride flag(const std::string& key, double v) {
  const std::string name = key.substr(key.find('.') + 1);
  return {key, v, "--" + name};
}

std::string error_text(const std::string& text, const c2::SceneOverrides& o) {
  try {
    c2::parse_scene(text, "o.toml", o);
  } catch (const c2::SceneError& e) {
    return e.key() + " | " + e.what();
  }
  return "";
}

} // namespace

// Reported by a new user: "give run.period or run.duration" was the message, and --duration 500
// failed with it, because the file was validated before the overrides were applied.
TEST(Overrides, ADurationFixesIncommensurateFrequencies) {
  EXPECT_NE(error_text(incommensurate, {}).find("run.period | o.toml: run.period: missing"),
            std::string::npos);
  const c2::Scene s = c2::parse_scene(incommensurate, "o.toml", {flag("run.duration", 500)});
  EXPECT_EQ(s.run.duration, 500.0);
  EXPECT_EQ(c2::run_duration(s), 500.0);
  const c2::Scene p = c2::parse_scene(incommensurate, "o.toml", {flag("run.period", 20)});
  EXPECT_EQ(c2::run_duration(p), 40 * 20.0);
}

TEST(Overrides, MessagesNameTheFlag) {
  EXPECT_EQ(error_text(incommensurate, {flag("run.duration", 5e9)}),
            "run.duration | o.toml: --duration = 5e+09 (run.duration): must be a finite number > 0 "
            "and <= 1e9");
  // The value as given, not rounded to six decimals.
  EXPECT_EQ(error_text("[system]\nmu_k = 0\n", {flag("run.alpha", -1e-300)}),
            "run.alpha | o.toml: --alpha = -1e-300 (run.alpha): must be a finite number > 0 and <= "
            "1e12");
  EXPECT_NE(error_text("[system]\nmu_k = 0\n", {{"run.model", std::string("xai"), "--model"}})
                .find("--model = \"xai\" (run.model): must be one of"),
            std::string::npos);
  EXPECT_NE(error_text("[system]\nmu_k = 0\n", {flag("run.periods", 1e12)})
                .find("--periods = 1e+12 (run.periods): the run would last"),
            std::string::npos);
  EXPECT_NE(error_text("[system]\nmu_k = 0\n[run]\nmodel = \"xia\"\nmethod = \"rk4\"\n",
                       {flag("run.dt", 1e6)})
                .find("--dt = 1e+06 (run.dt): must be at most the run length"),
            std::string::npos);
  EXPECT_NE(error_text("[system]\nmu_k = 0\n", {flag("run.frobnicate", 1)})
                .find("--frobnicate (run.frobnicate): unknown key"),
            std::string::npos);
  EXPECT_NE(error_text("run = 5\n[system]\nmu_k = 0\n", {flag("run.alpha", 1)})
                .find("run | o.toml:1:7: run = 5: is not a table, so --alpha cannot set run.alpha"),
            std::string::npos);
}

// Validated once, after everything that sets the scene: a file value an override replaces is
// never judged on its own.
TEST(Overrides, ReplaceBeforeValidation) {
  const std::string bad_alpha = "[system]\nmu_k = 0\n[run]\nmodel = \"xia\"\nalpha = -5\n";
  EXPECT_NE(error_text(bad_alpha, {}).find("run.alpha = -5"), std::string::npos);
  EXPECT_EQ(c2::parse_scene(bad_alpha, "o.toml", {flag("run.alpha", 50)}).run.alpha, 50.0);
  // Keys anywhere, with their own types: integers, strings.
  const c2::Scene s = c2::parse_scene("[system]\nmu_k = 0.1\n", "o.toml",
                                      {{"system.xi", 0.5, "xi="},
                                       {"run.max_steps", 77LL, "max_steps="},
                                       {"forcing.x.beta", 0.3, "beta="},
                                       {"forcing.x.Omega", 2.0, "Omega="}});
  EXPECT_EQ(s.system.xi_y, 0.5);
  EXPECT_EQ(s.run.max_steps, 77);
  EXPECT_EQ(s.forcing.x.harmonics().at(0).beta, 0.3);
}

// A model override that changes the model drops the file's method (chosen for the file's model).
TEST(Overrides, ChangingTheModelDropsTheFilesMethod) {
  const std::string rk4 = "[system]\nmu_k = 0.1\n[run]\nmodel = \"xia\"\nmethod = \"rk4\"\n";
  const auto with = [&](const c2::SceneOverrides& o) { return c2::parse_scene(rk4, "o.toml", o); };
  const c2::Scene exact = with({{"run.model", std::string("exact"), "--model"}});
  EXPECT_EQ(exact.run.model, c2::Model::exact);
  EXPECT_EQ(exact.run.method, c2::Method::automatic);
  const c2::Scene same = with({{"run.model", std::string("xia"), "--model"}});
  EXPECT_EQ(same.run.method, c2::Method::rk4);
  const c2::Scene both = with({{"run.model", std::string("moreau"), "--model"},
                               {"run.method", std::string("moreau"), "--method"}});
  EXPECT_EQ(both.run.method, c2::Method::moreau);
  EXPECT_NE(error_text(rk4, {{"run.method", std::string("event"), "--method"}})
                .find("--method = \"event\" (run.method): does not fit model \"xia\""),
            std::string::npos);
}

// The value as the user typed it, when the override carries it (the command line does).
TEST(Overrides, TheValueAsTyped) {
  EXPECT_EQ(error_text("[system]\nmu_k = 0\n", {{"run.alpha", -1e-300, "--alpha", "-1E-300"}}),
            "run.alpha | o.toml: --alpha = -1E-300 (run.alpha): must be a finite number > 0 and <= "
            "1e12");
  EXPECT_NE(
      error_text("[system]\nmu_k = 0\n", {{"run.model", std::string("nope"), "--model", "nope"}})
          .find("o.toml: --model = nope (run.model): must be one of"),
      std::string::npos);
}
