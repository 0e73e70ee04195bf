// Valid scene files parse to the expected values: every key, the defaults, both spellings of
// the damping, harmonic sums, integers where floats are expected, the model "moreau".
#include <gtest/gtest.h>

#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "coulomb2d/scene_file.hpp"

namespace c2 = coulomb2d;

namespace {

c2::Scene parse(const std::string& text) {
  return c2::parse_scene(text, "test.toml");
}

// The key a SceneError names, or "" when the text parses.
std::string error_key(const std::string& text) {
  try {
    parse(text);
  } catch (const c2::SceneError& e) {
    return e.key();
  }
  return "";
}

std::string error_text(const std::string& text) {
  try {
    parse(text);
  } catch (const c2::SceneError& e) {
    return e.what();
  }
  return "";
}

} // namespace

TEST(ParseScene, EveryKey) {
  const c2::Scene s = parse(R"(
title = "Fig. 6: elliptic orbit, two stops per cycle"
[system]
xi_x = 1.0
xi_y = 0.5
mu_s = 0.5
mu_k = 0.4
[forcing.x]
beta = 0.5
Omega = 0.2
phi = 0.1
[forcing.y]
beta = -0.25
Omega = 0.3
phi = 0.7853981633974483
[start]
x = 0.1
y = -0.2
vx = 0.3
vy = -0.4
[run]
model = "xia-isotropic"
method = "rosenbrock4"
alpha = 500.0
stick_resultant = "literal"
periods = 12.5
period = 31.0
duration = 400.0
rtol = 1e-9
atol = 1e-11
dt = 2e-3
theta = 0.75
stick_speed = 1e-2
stick_min_duration = 0.0
max_steps = 12345
)");
  EXPECT_EQ(s.title, "Fig. 6: elliptic orbit, two stops per cycle");
  EXPECT_EQ(s.source, std::filesystem::path("test.toml"));
  EXPECT_EQ(s.system.xi_x, 1.0);
  EXPECT_EQ(s.system.xi_y, 0.5);
  EXPECT_EQ(s.system.mu_s, 0.5);
  EXPECT_EQ(s.system.mu_k, 0.4);
  ASSERT_EQ(s.forcing.x.harmonics().size(), 1u);
  EXPECT_EQ(s.forcing.x.harmonics()[0].beta, 0.5);
  EXPECT_EQ(s.forcing.x.harmonics()[0].Omega, 0.2);
  EXPECT_EQ(s.forcing.x.harmonics()[0].phi, 0.1);
  ASSERT_EQ(s.forcing.y.harmonics().size(), 1u);
  EXPECT_EQ(s.forcing.y.harmonics()[0].beta, -0.25);
  EXPECT_EQ(s.forcing.y.harmonics()[0].Omega, 0.3);
  EXPECT_EQ(s.forcing.y.harmonics()[0].phi, 0.7853981633974483);
  EXPECT_EQ(s.start, (c2::State{0.1, -0.2, 0.3, -0.4}));
  EXPECT_EQ(s.run.model, c2::Model::xia_isotropic);
  EXPECT_EQ(s.run.method, c2::Method::rosenbrock4);
  EXPECT_EQ(s.run.alpha, 500.0);
  EXPECT_EQ(s.run.stick_resultant, c2::StickResultant::literal);
  EXPECT_EQ(s.run.periods, 12.5);
  EXPECT_EQ(s.run.period, 31.0);
  EXPECT_EQ(s.run.duration, 400.0);
  EXPECT_EQ(s.run.rtol, 1e-9);
  EXPECT_EQ(s.run.atol, 1e-11);
  EXPECT_EQ(s.run.dt, 2e-3);
  EXPECT_EQ(s.run.theta, 0.75);
  EXPECT_EQ(s.run.stick_speed, 1e-2);
  EXPECT_EQ(s.run.stick_min_duration, 0.0);
  EXPECT_EQ(s.run.max_steps, 12345);
}

TEST(ParseScene, Defaults) {
  const c2::Scene s = parse("[system]\nmu_k = 0.3\n");
  const c2::RunSettings d;
  EXPECT_EQ(s.title, "");
  EXPECT_EQ(s.system.xi_x, 0.0);
  EXPECT_EQ(s.system.xi_y, 0.0);
  EXPECT_EQ(s.system.mu_k, 0.3);
  EXPECT_EQ(s.system.mu_s, 0.3) << "mu_s defaults to mu_k";
  EXPECT_TRUE(s.forcing.x.unforced());
  EXPECT_TRUE(s.forcing.y.unforced());
  EXPECT_TRUE(s.forcing.x.harmonics().empty());
  EXPECT_EQ(s.start, (c2::State{0, 0, 0, 0}));
  EXPECT_EQ(s.run.model, d.model);
  EXPECT_EQ(s.run.model, c2::Model::exact) << "the exact law unless the scene names a model";
  EXPECT_EQ(s.run.method, c2::Method::automatic);
  EXPECT_EQ(s.run.alpha, 1000.0);
  EXPECT_EQ(s.run.stick_resultant, c2::StickResultant::consistent);
  EXPECT_EQ(s.run.periods, 40.0);
  EXPECT_FALSE(s.run.period);
  EXPECT_FALSE(s.run.duration);
  EXPECT_FALSE(s.run.rtol);
  EXPECT_FALSE(s.run.atol);
  EXPECT_EQ(s.run.dt, d.dt);
  EXPECT_EQ(s.run.theta, d.theta);
  EXPECT_EQ(s.run.stick_speed, d.stick_speed);
  EXPECT_EQ(s.run.stick_min_duration, d.stick_min_duration);
  EXPECT_EQ(s.run.max_steps, d.max_steps);
  // Unforced: the statistics period is the natural period.
  EXPECT_DOUBLE_EQ(*c2::statistics_period(s), 2 * std::numbers::pi);
}

TEST(ParseScene, EmptyTablesTakeDefaults) {
  const c2::Scene s = parse("[system]\nmu_k = 0\n[start]\n[run]\n[forcing]\n");
  EXPECT_EQ(s.run.alpha, 1000.0);
  EXPECT_EQ(s.start, (c2::State{0, 0, 0, 0}));
  EXPECT_TRUE(s.forcing.x.harmonics().empty());
}

TEST(ParseScene, XiForBothAxes) {
  const c2::Scene s = parse("[system]\nxi = 0.7\nmu_k = 0.1\n");
  EXPECT_EQ(s.system.xi_x, 0.7);
  EXPECT_EQ(s.system.xi_y, 0.7);
  EXPECT_TRUE(s.system.isotropic_damping());
}

TEST(ParseScene, XiPerAxis) {
  const c2::Scene s = parse("[system]\nxi_x = 0.7\nxi_y = 0.2\nmu_k = 0.1\n");
  EXPECT_EQ(s.system.xi_x, 0.7);
  EXPECT_EQ(s.system.xi_y, 0.2);
  EXPECT_FALSE(s.system.isotropic_damping());
}

TEST(ParseScene, XiRules) {
  EXPECT_EQ(error_key("[system]\nxi = 1\nxi_x = 1\nmu_k = 0.1\n"), "system.xi");
  EXPECT_EQ(error_key("[system]\nxi_x = 1\nmu_k = 0.1\n"), "system.xi_y");
  EXPECT_EQ(error_key("[system]\nxi_y = 1\nmu_k = 0.1\n"), "system.xi_x");
  // A negative xi is named as written: xi, not xi_x.
  EXPECT_EQ(error_key("[system]\nxi = -1\nmu_k = 0.1\n"), "system.xi");
  EXPECT_EQ(error_key("[system]\nxi_x = 1\nxi_y = -1\nmu_k = 0.1\n"), "system.xi_y");
}

TEST(ParseScene, Harmonics) {
  const c2::Scene s = parse(R"(
[system]
mu_k = 0.1
[forcing.x]
harmonics = [{ beta = 0.4, Omega = 0.3, phi = 0.5 }, { beta = 0.1, Omega = 0.9 }]
[forcing.y]
beta = 0.2
Omega = 0.6
)");
  const auto& h = s.forcing.x.harmonics();
  ASSERT_EQ(h.size(), 2u);
  EXPECT_EQ(h[0].beta, 0.4);
  EXPECT_EQ(h[0].Omega, 0.3);
  EXPECT_EQ(h[0].phi, 0.5);
  EXPECT_EQ(h[1].beta, 0.1);
  EXPECT_EQ(h[1].Omega, 0.9);
  EXPECT_EQ(h[1].phi, 0.0);
  EXPECT_NEAR(*c2::statistics_period(s), 2 * std::numbers::pi / 0.3, 1e-9);
}

TEST(ParseScene, HarmonicsAsArrayOfTables) {
  const c2::Scene s = parse(R"(
[system]
mu_k = 0.1
[[forcing.y.harmonics]]
beta = 0.4
Omega = 0.3
[[forcing.y.harmonics]]
beta = 0.1
Omega = 0.6
phi = 1.0
)");
  ASSERT_EQ(s.forcing.y.harmonics().size(), 2u);
  EXPECT_EQ(s.forcing.y.harmonics()[1].phi, 1.0);
  EXPECT_TRUE(s.forcing.x.unforced());
}

TEST(ParseScene, OneTermSumEqualsHarmonic) {
  const c2::Scene a =
      parse("[system]\nmu_k = 0.1\n[forcing.x]\nbeta = 0.5\nOmega = 0.2\nphi = 0.3\n");
  const c2::Scene b = parse(
      "[system]\nmu_k = 0.1\n[forcing.x]\nharmonics = [{beta = 0.5, Omega = 0.2, phi = 0.3}]\n");
  ASSERT_EQ(b.forcing.x.harmonics().size(), 1u);
  for (double t : {0.0, 1.0, 17.5}) EXPECT_EQ(a.forcing.x.value(t), b.forcing.x.value(t));
}

TEST(ParseScene, HarmonicsErrorsNameTheTerm) {
  EXPECT_EQ(error_key("[system]\nmu_k = 0\n[forcing.x]\nharmonics = [{beta = 1, Omega = 1}, "
                      "{beta = 1, Omega = -1}]\n"),
            "forcing.x.harmonics[1].Omega");
  EXPECT_EQ(error_key("[system]\nmu_k = 0\n[forcing.x]\nharmonics = [{beta = 1, Omega = 1}, "
                      "{beta = 1}]\n"),
            "forcing.x.harmonics[1].Omega");
  EXPECT_EQ(error_key("[system]\nmu_k = 0\n[forcing.x]\nharmonics = [{beta = 1, omega = 1}]\n"),
            "forcing.x.harmonics[0].omega");
  EXPECT_EQ(error_key("[system]\nmu_k = 0\n[forcing.x]\nharmonics = [{beta = nan, Omega = 1}]\n"),
            "forcing.x.harmonics[0].beta");
  EXPECT_EQ(error_key("[system]\nmu_k = 0\n[forcing.x]\nharmonics = []\n"), "forcing.x.harmonics");
  EXPECT_EQ(error_key("[system]\nmu_k = 0\n[forcing.x]\nharmonics = [1, 2]\n"),
            "forcing.x.harmonics[0]");
  EXPECT_EQ(error_key("[system]\nmu_k = 0\n[forcing.x]\nbeta = 1\nharmonics = [{beta = 1, Omega "
                      "= 1}]\n"),
            "forcing.x.harmonics");
}

TEST(ParseScene, IntegersWhereFloatsAreExpected) {
  const c2::Scene s = parse(R"(
[system]
xi = 1
mu_s = 1
mu_k = 0
[forcing.x]
beta = 2
Omega = 1
phi = 0
[start]
x = 3
[run]
alpha = 100
periods = 40
dt = 1
theta = 1
)");
  EXPECT_EQ(s.system.xi_x, 1.0);
  EXPECT_EQ(s.system.mu_s, 1.0);
  EXPECT_EQ(s.forcing.x.harmonics()[0].beta, 2.0);
  EXPECT_EQ(s.start[c2::ix], 3.0);
  EXPECT_EQ(s.run.alpha, 100.0);
  EXPECT_EQ(s.run.periods, 40.0);
  EXPECT_EQ(s.run.dt, 1.0);
  EXPECT_EQ(s.run.theta, 1.0);
}

TEST(ParseScene, Models) {
  const auto model = [](const std::string& m, const std::string& method = "") {
    return parse("[system]\nmu_k = 0.1\n[run]\nmodel = \"" + m + "\"\n" +
                 (method.empty() ? "" : "method = \"" + method + "\"\n"))
        .run;
  };
  EXPECT_EQ(model("xia").model, c2::Model::xia);
  EXPECT_EQ(model("xia-isotropic").model, c2::Model::xia_isotropic);
  EXPECT_EQ(model("exact").model, c2::Model::exact);
  EXPECT_EQ(model("exact").method, c2::Method::automatic);
  EXPECT_EQ(model("exact", "event").method, c2::Method::event);
  EXPECT_EQ(model("exact", "moreau").method, c2::Method::moreau);
  // "moreau" is the exact model with method moreau.
  EXPECT_EQ(model("moreau").model, c2::Model::exact);
  EXPECT_EQ(model("moreau").method, c2::Method::moreau);
  EXPECT_EQ(model("moreau", "auto").method, c2::Method::moreau);
  EXPECT_EQ(model("moreau", "moreau").method, c2::Method::moreau);
  EXPECT_EQ(model("xia", "dopri5").method, c2::Method::dopri5);
  EXPECT_EQ(model("xia", "rk4").method, c2::Method::rk4);
  EXPECT_EQ(model("xia-isotropic", "rosenbrock4").method, c2::Method::rosenbrock4);
}

TEST(ParseScene, MethodMustFitModel) {
  for (const char* bad :
       {"model = \"moreau\"\nmethod = \"event\"", "model = \"moreau\"\nmethod = \"rk4\"",
        "model = \"exact\"\nmethod = \"dopri5\"", "model = \"xia\"\nmethod = \"event\"",
        "model = \"xia-isotropic\"\nmethod = \"moreau\""})
    EXPECT_EQ(error_key(std::string("[system]\nmu_k = 0.1\n[run]\n") + bad + "\n"), "run.method")
        << bad;
}

TEST(ParseScene, DottedKeysAndInlineTables) {
  const c2::Scene s =
      parse("system = { mu_k = 0.2, xi = 0.5 }\nforcing.x.beta = 1.0\nforcing.x.Omega = 0.5\n"
            "run.periods = 3\n");
  EXPECT_EQ(s.system.mu_k, 0.2);
  EXPECT_EQ(s.system.xi_y, 0.5);
  EXPECT_EQ(s.forcing.x.harmonics()[0].beta, 1.0);
  EXPECT_EQ(s.run.periods, 3.0);
}

TEST(ParseScene, BetaZeroAllowsOmegaZeroAndNegativeBeta) {
  EXPECT_EQ(error_key("[system]\nmu_k = 0\n[forcing.x]\nbeta = 0\nOmega = 0\n"), "");
  EXPECT_EQ(error_key("[system]\nmu_k = 0\n[forcing.x]\nbeta = -1\nOmega = 1\n"), "");
  EXPECT_EQ(error_key("[system]\nmu_k = 0\n[forcing.x]\nbeta = 1\nOmega = 0\n"), "forcing.x.Omega");
}

TEST(ParseScene, CommonPeriodOrRunPeriodOrDuration) {
  const std::string incommensurate = "[system]\nmu_k = 0.1\n[forcing.x]\nbeta = 1\nOmega = 1\n"
                                     "[forcing.y]\nbeta = 1\nOmega = 1.4142135623730951\n";
  EXPECT_EQ(error_key(incommensurate), "run.period");
  EXPECT_NE(error_text(incommensurate).find("no common period within 1000 cycles"),
            std::string::npos);
  EXPECT_EQ(error_key(incommensurate + "[run]\nperiod = 10\n"), "");
  EXPECT_EQ(error_key(incommensurate + "[run]\nduration = 100\n"), "");
}

TEST(ParseScene, RunLengthLimit) {
  EXPECT_EQ(error_key("[system]\nmu_k = 0\n[run]\nperiods = 1e9\n"), "run.periods");
  EXPECT_EQ(error_key("[system]\nmu_k = 0\n[run]\nperiod = 1e8\nperiods = 11\n"), "run.periods");
  EXPECT_EQ(error_key("[system]\nmu_k = 0\n[run]\nperiod = 1e8\nperiods = 10\n"), "");
  EXPECT_EQ(error_key("[system]\nmu_k = 0\n[run]\nduration = 2e9\n"), "run.duration");
  // run.duration overrides periods x period.
  EXPECT_EQ(error_key("[system]\nmu_k = 0\n[run]\nperiods = 1e12\nduration = 10\n"), "");
}

TEST(ParseScene, DtAtMostTheRunForFixedStepMethods) {
  EXPECT_EQ(error_key("[system]\nmu_k = 0\n[run]\nmodel = \"xia\"\nmethod = \"rk4\"\nduration = "
                      "1\ndt = 2\n"),
            "run.dt");
  EXPECT_EQ(error_key("[system]\nmu_k = 0\n[run]\nmodel = \"moreau\"\nduration = 1\ndt = 2\n"),
            "run.dt");
  // dopri5 and the event solver do not use dt.
  EXPECT_EQ(error_key("[system]\nmu_k = 0\n[run]\nmodel = \"xia\"\nduration = 1\ndt = 2\n"), "");
  EXPECT_EQ(error_key("[system]\nmu_k = 0\n[run]\nduration = 1\ndt = 2\n"), "");
}

TEST(ParseScene, MessageFormat) {
  const std::string text = "[system]\nmu_k = 0.1\n[run]\nalpha = -5\n";
  EXPECT_EQ(error_text(text),
            "test.toml:4:9: run.alpha = -5: must be a finite number > 0 and <= 1e12");
  try {
    parse(text);
    FAIL();
  } catch (const c2::SceneError& e) {
    EXPECT_EQ(e.file(), "test.toml");
    EXPECT_EQ(e.key(), "run.alpha");
    EXPECT_EQ(e.allowed(), "a finite number > 0 and <= 1e12");
  }
  EXPECT_NE(error_text("[system]\nmu_k = \"0.4\"\n").find("wrong type (a string)"),
            std::string::npos);
  EXPECT_NE(error_text("[system]\nmu_k = true\n").find("wrong type (a boolean)"),
            std::string::npos);
  EXPECT_NE(error_text("[system]\nmu_k = nan\n").find("system.mu_k = nan: must be a finite"),
            std::string::npos);
  EXPECT_NE(error_text("[system]\nmu_k = -inf\n").find("system.mu_k = -inf"), std::string::npos);
  EXPECT_NE(error_text("[system]\nmu_k = 0.4\nmu_s = 0.1\n")
                .find("system.mu_s = 0.1: must be a "
                      "finite number >= mu_k (0.4)"),
            std::string::npos);
}

TEST(ParseScene, SyntaxErrorsGiveLineAndColumn) {
  try {
    parse("[system]\nmu_k = 0.1\nxi = = 2\n");
    FAIL();
  } catch (const c2::SceneError& e) {
    EXPECT_EQ(e.key(), "(syntax)");
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("test.toml:3:", 0), 0u) << what;
    EXPECT_NE(what.find("(syntax): not valid TOML"), std::string::npos) << what;
  }
}

TEST(ParseScene, SeriesFileMustExist) {
  const std::string t = "[system]\nmu_k = 0\n[forcing.y]\nseries = \"F.csv\"\n";
  EXPECT_EQ(error_key(t), "forcing.y.series");
  EXPECT_NE(error_text(t).find("cannot read the series file"), std::string::npos);
}

TEST(ReadScene, SeriesRelativeToTheSceneFile) {
  // tests/scene/data/short_series.csv: (0, 0), (10, 0.5), (20, 0), read from a scene in
  // tests/scene/invalid/../ (the path is relative to the scene file, not the working folder).
  const std::string dir = std::string(COULOMB2D_TEST_DATA) + "/scene/data";
  const std::string file = dir + "/series_scene.toml";
  {
    std::ofstream f(file);
    f << "[system]\nmu_k = 0.1\n[forcing.x]\nseries = \"short_series.csv\"\n"
         "interpolation = \"cubic\"\n[run]\nduration = 20.0\n";
  }
  const c2::Scene s = c2::read_scene(file);
  std::remove(file.c_str());
  ASSERT_NE(s.forcing.x.series(), nullptr);
  EXPECT_EQ(s.forcing.x.series()->interpolation(), c2::Series::Interpolation::cubic);
  EXPECT_DOUBLE_EQ(s.forcing.x.value(10.0), 0.5);
  EXPECT_TRUE(s.forcing.y.unforced());
  EXPECT_FALSE(c2::statistics_period(s).has_value()); // a series has no period
}

TEST(ReadScene, MissingFileAndDirectory) {
  for (const std::string& path :
       {std::string("/nonexistent/scene.toml"), std::string(COULOMB2D_TEST_DATA) + "/scene"}) {
    try {
      c2::read_scene(path);
      FAIL() << path;
    } catch (const c2::SceneError& e) {
      EXPECT_EQ(e.key(), "(file)");
      EXPECT_EQ(e.file(), path);
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
    }
  }
}

TEST(ReadScene, RefusesHugeFilesUnparsed) {
  const auto path = std::filesystem::temp_directory_path() / "coulomb2d-huge-scene.toml";
  {
    std::ofstream out(path, std::ios::binary);
    out << "[system]\nmu_k = 0.1\n";
    out << std::string(c2::scene_max_file_bytes, '#') << "\n";
  }
  try {
    c2::read_scene(path);
    ADD_FAILURE();
  } catch (const c2::SceneError& e) {
    EXPECT_EQ(e.key(), "(file)");
    EXPECT_NE(std::string(e.what()).find("larger than"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(ReadScene, ReadsAValidFile) {
  const auto path = std::filesystem::temp_directory_path() / "coulomb2d-valid-scene.toml";
  {
    std::ofstream out(path, std::ios::binary);
    out << "[system]\nmu_k = 0.1\n[forcing.x]\nbeta = 1\nOmega = 0.5\n";
  }
  const c2::Scene s = c2::read_scene(path);
  EXPECT_EQ(s.source, path);
  EXPECT_EQ(s.system.mu_k, 0.1);
  std::filesystem::remove(path);
}

// The guard in front of toml++ (its 3.3.0 whitespace tables are undefined behaviour for some
// non-ASCII code points) leaves valid TOML alone: non-ASCII text in strings and comments, every
// kind of string, escapes, quotes inside multi-line strings, a byte order mark.
TEST(ParseScene, NonAsciiInStringsAndComments) {
  const c2::Scene s = parse("\xEF\xBB\xBF# Réglage — Fig. 6 ✓\n"
                            "title = \"Caf\xC3\xA9 \\\"ü\\\" \\\\ ✓ # not a comment\"\n"
                            "[system] # ü é\n"
                            "mu_k = 0.4 # § ¶\n"
                            "'mu_s' = 0.5\n"
                            "[run]\n"
                            "model = 'xia' # '''\n");
  EXPECT_EQ(s.title, "Caf\xC3\xA9 \"ü\" \\ ✓ # not a comment");
  EXPECT_EQ(s.system.mu_s, 0.5);
  const c2::Scene ml =
      parse("title = \"\"\"\nline ü \"quoted\" \"\"inner\"\" \\\n   x é\\u00e9 §\"\"\"\"\n"
            "[system]\nmu_k = 0.1\n");
  EXPECT_EQ(ml.title, "line ü \"quoted\" \"\"inner\"\" x é\xC3\xA9 §\"");
  const c2::Scene lit = parse("title = '''\nü 'x' ''y'' \\ é''''\n[system]\nmu_k = 0.1\n");
  EXPECT_EQ(lit.title, "ü 'x' ''y'' \\ é'");
}

TEST(ParseScene, NonAsciiWhereTomlppWouldMisbehave) {
  EXPECT_EQ(error_key("[system]\nmu_k = 0.4\xCC\xAA\n"), "(syntax)");
  EXPECT_EQ(error_key("\xCC\xAA"), "(syntax)");
  EXPECT_EQ(error_key("[sys\xC3\xA9tem]\nmu_k = 0.4\n"), "(syntax)");
  EXPECT_EQ(error_key("title = \"\"\"\\\n\xC2\xA7\"\"\"\n[system]\nmu_k = 0\n"), "(syntax)");
  EXPECT_EQ(error_key("title = \"\"\"a\\ \xC2\xA7\"\"\"\n[system]\nmu_k = 0\n"), "(syntax)");
  EXPECT_EQ(error_key("title = \"\"\"a\\\xC2\xA7\"\"\"\n[system]\nmu_k = 0\n"), "(syntax)");
  const std::string what = error_text("[system]\nmu_k = 0.4 \xCC\xAA\n");
  EXPECT_EQ(what.rfind("test.toml:2:12: (syntax)", 0), 0u) << what;
}

// Found by fuzzing: a very long unknown key is cut in the message, and key() is what the message
// shows (printable, cut), so that the message always contains key().
TEST(ParseScene, LongAndStrangeKeysAreShownCut) {
  const std::string long_key(300, 'H');
  try {
    parse("[" + long_key + "]\n");
    FAIL();
  } catch (const c2::SceneError& e) {
    EXPECT_LE(e.key().size(), 203u);
    EXPECT_EQ(e.key().rfind("HHHH", 0), 0u);
    EXPECT_NE(std::string(e.what()).find(e.key()), std::string::npos);
  }
  EXPECT_EQ(error_key("[system]\nmu_k = 0\n\"a\\u0007b\" = 1\n"), "system.\"a\\x07b\"");
}

// Found by fuzzing: the empty key '' is shown quoted, as are keys that cannot be bare.
TEST(ParseScene, KeysThatCannotBeBareAreQuoted) {
  EXPECT_EQ(error_key("'' = 0.5\n"), "\"\"");
  EXPECT_EQ(error_key("[system]\nmu_k = 0\n\"mu k\" = 1\n"), "system.\"mu k\"");
  EXPECT_EQ(error_key("[system]\nmu_k = 0\n\"mu.k\" = 1\n"), "system.\"mu.k\"");
}

// Found by fuzzing (the quote guard assumed every '"' opens a string): a quote right after a value
// is part of the bare value as toml++ looks ahead for the value's end, so non-ASCII after it is
// outside any string, and is refused before toml++ sees it.
TEST(ParseScene, QuoteAfterAValueOpensNoString) {
  for (const std::string& text : std::vector<std::string>{
           "u=0\"\xC3\xBC", "[system]\nmu_k = 0.4\"\xC3\xBC\"\n", "a = [1, 2\"\xC3\xBC\"]\n",
           "a = {b = 1\"\xC3\xBC\"}\n", "a = tru\"\xC3\xBC\n", "a = 1979-05-27\"\xC3\xBC\"\n"}) {
    const std::string what = error_text(text);
    EXPECT_EQ(error_key(text), "(syntax)") << text;
    EXPECT_NE(what.find("a non-ASCII character outside a string or comment"), std::string::npos)
        << what;
  }
  EXPECT_EQ(error_text("u=0\"\xC3\xBC").rfind("test.toml:1:5: (syntax)", 0), 0u);
  // Not TOML, but ASCII to the line's end: toml++ reports it, and sees nothing after that line.
  const std::string ascii = error_text("[system]\nmu_k = 0.4 \"x\"\n\xC3\xBC\n");
  EXPECT_EQ(ascii.rfind("test.toml:2:", 0), 0u) << ascii;
  EXPECT_NE(ascii.find("not valid TOML"), std::string::npos) << ascii;
  // Non-ASCII later on the line of a syntax error: refused by the lexer at the error.
  const std::string later = error_text("[system]\nmu_k = 0.4 x # \xC3\xBC\n");
  EXPECT_EQ(later.rfind("test.toml:2:12: (syntax): not valid TOML: expected the end of the line "
                        "after a value, saw 'x'",
                        0),
            0u)
      << later;
}

// The lexer reads TOML as TOML: valid text with non-ASCII in every place where TOML allows it
// reaches the scene rules (the errors below are the reader's, not syntax errors).
TEST(ParseScene, TheLexerAcceptsValidToml) {
  const std::string ok = "\xEF\xBB\xBF# \xC3\xBC\r\n"
                         "title = '''\n\xC3\xBC ''quoted'' '''  # \xC3\xBC\r\n"
                         "[ system ]   # \xC3\xA9\n"
                         "\"mu_k\" = 0.4\n"
                         "system2 = 1\n";
  EXPECT_EQ(error_key(ok), "system.system2");
  // Arrays over several lines with comments, inline tables, quoted keys with dots in them, a
  // dotted key with blanks around the dots, a date-time with a space, multi-line strings with
  // quotes and escapes before their end.
  EXPECT_EQ(error_key("[system]\nmu_k = 0.1\n[forcing . \"x\"]\nharmonics = [ # \xC3\xBC\n"
                      "  { beta = 0.4, \"Omega\" = 0.3 }, # \xC3\xA9\n"
                      "  {beta=1,Omega=2,phi=3},\n]\n"),
            "");
  EXPECT_EQ(error_key("title = 1979-05-27 07:32:00Z # \xC3\xBC\n"), "title");
  EXPECT_EQ(error_key("title = \"\"\"\xC3\xBC \"\" \\\"\"\"\"\"\n[system]\nmu_k = 0\n"), "");
  EXPECT_EQ(error_key("title = \"\xC3\xBC \\\" # [ {\"\n[system]\nmu_k = 0\n\"a.b\" = 1\n"),
            "system.\"a.b\"");
  EXPECT_EQ(error_key("[[system]]\nmu_k = 0\n"), "system");
}

// Found by a hostile user: a key dotted 4 000 - 400 000 levels deep overflowed toml++'s stack
// (it recurses once per level). Depth (key segments plus array levels) is bounded before parsing.
TEST(ParseScene, DeepNestingIsRefusedBeforeParsing) {
  const auto dotted = [](int n) {
    std::string k = "a";
    for (int i = 1; i < n; ++i) k += ".a";
    return k;
  };
  const std::string deep = "nested deeper than 16 levels";
  for (const std::string& text : std::vector<std::string>{
           dotted(17) + " = 1\n", dotted(400'000) + " = 1\n", "[" + dotted(17) + "]\n",
           "[[" + dotted(16) + "]]\n", "[" + dotted(10) + "]\n" + dotted(7) + " = 1\n",
           "a = " + std::string(16, '[') + std::string(16, ']') + "\n",
           "a = [{b = [{c = [{d = [{e = [{f = [{g = [{h = [{i = 1}]}]}]}]}]}]}]}]\n"}) {
    EXPECT_EQ(error_key(text), "(syntax)") << text.substr(0, 60);
    EXPECT_NE(error_text(text).find(deep), std::string::npos) << error_text(text);
  }
  // Refused at the first segment too deep.
  EXPECT_EQ(error_text(dotted(400'000) + " = 1\n").rfind("test.toml:1:33: (syntax)", 0), 0u);
  // 16 levels are not too deep (and then an unknown key).
  EXPECT_EQ(error_key(dotted(16) + " = 1\n"), "a");
  EXPECT_EQ(error_key("a = " + std::string(15, '[') + std::string(15, ']') + "\n"), "a");
}

TEST(ParseScene, RefusesHugeTextUnparsed) {
  const std::string text = "[system]\nmu_k = 0.1\n" + std::string(c2::scene_max_file_bytes, '#');
  EXPECT_EQ(error_key(text), "(file)");
  EXPECT_NE(error_text(text).find("larger than 1024 KiB"), std::string::npos);
}

// One file with t,Fx,Fy drives both axes (the column by name or number); extend lets a run outlast
// the samples, and without it the message gives both spans.
TEST(ReadScene, OneSeriesFileForBothAxesAndExtend) {
  const std::string csv = std::string(COULOMB2D_TEST_DATA) + "/scene/data/three_columns.csv";
  const std::string axes = "[system]\nmu_k = 0.1\n[forcing.x]\nseries = \"" + csv +
                           "\"\ncolumn = \"Fx\"\n[forcing.y]\nseries = \"" + csv +
                           "\"\ncolumn = 3\ninterpolation = \"cubic\"\n";
  const c2::Scene s = parse(axes + "[run]\nduration = 20.0\n");
  EXPECT_EQ(s.forcing.x.series()->values(), (std::vector<double>{0.1, 0.3, 0.5}));
  EXPECT_EQ(s.forcing.y.series()->values(), (std::vector<double>{0.2, 0.4, 0.6}));
  EXPECT_EQ(s.forcing.y.series()->interpolation(), c2::Series::Interpolation::cubic);
  EXPECT_EQ(s.forcing.x.series()->extension(), c2::Series::Extension::none);
  const std::string longer = axes + "[run]\nduration = 50.0\n";
  EXPECT_EQ(error_key(longer), "run.duration");
  EXPECT_NE(error_text(longer).find("the run lasts 50 time units (t = 0 ... 50), longer than the "
                                    "series of forcing.x (t = 0 ... 20)"),
            std::string::npos)
      << error_text(longer);
  std::string both = longer;
  both.insert(both.find("[forcing.y]"), "extend = \"hold\"\n");
  EXPECT_EQ(error_key(both), "run.duration") << "forcing.y still ends at t = 20";
  both.insert(both.find("[run]"), "extend = \"periodic\"\n");
  const c2::Scene e = parse(both);
  EXPECT_EQ(e.forcing.x.series()->extension(), c2::Series::Extension::hold);
  EXPECT_EQ(e.forcing.y.series()->extension(), c2::Series::Extension::periodic);
  EXPECT_EQ(e.forcing.x.value(45.0), 0.5);
  EXPECT_EQ(e.forcing.y.value(45.0), e.forcing.y.value(5.0));
}

// The default model is exact: a method of Xia's model in a scene without run.model says so.
TEST(ParseScene, AMethodWithoutAModelNamesTheDefault) {
  const std::string text = "[system]\nmu_k = 0.1\n[run]\nmethod = \"dopri5\"\n";
  EXPECT_EQ(error_key(text), "run.method");
  EXPECT_NE(error_text(text).find("does not fit model \"exact\" (the default: the scene names no "
                                  "run.model; give run.model = \"xia\" for Xia's model)"),
            std::string::npos)
      << error_text(text);
  EXPECT_EQ(error_key("[system]\nmu_k = 0.1\n[run]\nmodel = \"xia\"\nmethod = \"dopri5\"\n"), "");
}

// Found by fuzzing the lexer: after a date, a space and a digit, toml++ takes one more character
// whatever it is ('#', a line end) and looks on to the next terminator, so a non-ASCII character
// there reached its unreachable code. A valid date-time with a comment still reads.
TEST(ParseScene, DateSpaceDigitLooksAheadAsTomlppDoes) {
  for (const std::string& text :
       std::vector<std::string>{"b=1979-24-27 9#\xEF\xBB\xBD", "b=19_79-24-27 9#\xC3\xBC",
                                "b=1979-05-27 0\n\xC3\xBC = 1\n", "b=[1979-05-27 0#\xC3\xBC]",
                                "b={c=1979-05-27 0,\xC3\xBC}"}) {
    EXPECT_EQ(error_key(text), "(syntax)") << text;
    EXPECT_NE(error_text(text).find("a non-ASCII character outside a string or comment"),
              std::string::npos)
        << error_text(text);
  }
  EXPECT_EQ(error_key("title = 1979-05-27 07:32:00 # \xC3\xBC\n"), "title"); // a date-time
  EXPECT_EQ(error_key("title = 1979-05-27 # 1 \xC3\xBC\n"), "title");        // a date
}
