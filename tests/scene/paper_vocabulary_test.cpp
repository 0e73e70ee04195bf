// The paper's vocabulary in scene files: hints for the symbols of its captions and of physical
// models (zeta, mu, F0, omega, beta_x, ...), and angles in degrees or as multiples of pi.
#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include "coulomb2d/scene_file.hpp"

namespace c2 = coulomb2d;
constexpr double pi = std::numbers::pi;

namespace {

std::string error_text(const std::string& text) {
  try {
    c2::parse_scene(text, "v.toml");
  } catch (const c2::SceneError& e) {
    return e.key() + " | " + e.what();
  }
  return "";
}

double phi_x(const std::string& axis_lines) {
  return c2::parse_scene("[system]\nmu_k = 0.1\n[forcing.x]\nbeta = 1\nOmega = 1\n" + axis_lines,
                         "v.toml")
      .forcing.x.harmonics()
      .at(0)
      .phi;
}

} // namespace

TEST(PaperVocabulary, HintsForTheCaptionsSymbols) {
  const std::string zeta = error_text("[system]\nzeta = 0.05\nmu_k = 0.1\n");
  EXPECT_NE(zeta.find("system.zeta | v.toml:2:1: system.zeta: unknown key; write xi = 0.05 if this "
                      "is the paper's caption zeta (the captions of Figs. 6-7 write zeta for xi; "
                      "docs/physics.md, errata 10), or xi = 0.1 if it is a damping ratio"),
            std::string::npos)
      << zeta;
  EXPECT_NE(error_text("[system]\nzeta_y = 0.5\nmu_k = 0.1\n").find("write xi_y = 0.5"),
            std::string::npos);
  EXPECT_NE(error_text("zeta = 1\n[system]\nmu_k = 0.1\n").find("in [system], write xi = 1"),
            std::string::npos);
  // mu is 2 edits from xi and from mu_k: the hint is the friction law, never 'xi'.
  const std::string mu = error_text("[system]\nmu = 0.3\n");
  EXPECT_NE(mu.find("Coulomb friction has two coefficients: write mu_k = 0.3 (kinetic); mu_s "
                    "(static) defaults to mu_k"),
            std::string::npos)
      << mu;
  EXPECT_EQ(mu.find("did you mean"), std::string::npos) << mu;
  EXPECT_NE(error_text("[system]\nmu_static = 0.4\nmu_k = 0.1\n").find("write mu_s = 0.4"),
            std::string::npos);
  EXPECT_NE(error_text("[system]\nc = 8\nmu_k = 0.1\n").find("the scene is dimensionless"),
            std::string::npos);
}

TEST(PaperVocabulary, HintsForTheForcing) {
  const std::string base = "[system]\nmu_k = 0.1\n";
  EXPECT_NE(
      error_text(base + "[forcing.x]\nbeta = 1\nomega = 2\n")
          .find("did you mean 'Omega'? (the dimensionless frequency, Omega = omega sqrt(m/k)"),
      std::string::npos);
  EXPECT_NE(error_text(base + "[forcing]\nbeta_x = 0.5\n")
                .find("forcing.beta_x: unknown key; write beta = 0.5 in [forcing.x]"),
            std::string::npos);
  EXPECT_NE(error_text(base + "[forcing.y]\nbeta = 1\nOmega = 1\nphi_y = 0.7\n")
                .find("write phi = 0.7 in [forcing.y]"),
            std::string::npos);
  EXPECT_NE(error_text(base + "[forcing.x]\nF0 = 10\nOmega = 1\n").find("write beta = F0 / N"),
            std::string::npos);
  EXPECT_NE(error_text(base + "[forcing.x]\nbeta = 1\nOmega = 1\nphase = 1\n")
                .find("write phi (radians, a number or a string such as \"pi/4\") or phi_deg"),
            std::string::npos);
  EXPECT_NE(error_text(base + "[start]\nx0 = 1\n").find("write x = 1"), std::string::npos);
  EXPECT_NE(error_text(base + "[run]\nt_end = 100\n").find("write duration = 100"),
            std::string::npos);
}

// phi = "N*pi/M" is N * pi / M in double, exactly as the C or Python expression; a whole number
// of degrees is the same fraction of pi (phi_deg = 45 is bit for bit phi = "pi/4").
TEST(PaperVocabulary, AnglesAsMultiplesOfPiOrDegrees) {
  EXPECT_EQ(phi_x("phi = \"pi/4\"\n"), pi / 4);
  EXPECT_EQ(phi_x("phi = \"pi/3\"\n"), pi / 3);
  EXPECT_EQ(phi_x("phi = \"-pi/2\"\n"), -pi / 2);
  EXPECT_EQ(phi_x("phi = \"3*pi/4\"\n"), 3 * pi / 4);
  EXPECT_EQ(phi_x("phi = \" 3 * pi / 4 \"\n"), 3 * pi / 4);
  EXPECT_EQ(phi_x("phi = \"2pi\"\n"), 2 * pi);
  // (7 pi) / 6 and (7 / 6) pi differ in the last bit: the documented one is the first.
  ASSERT_NE(7 * pi / 6, 7.0 / 6.0 * pi);
  EXPECT_EQ(phi_x("phi = \"7*pi/6\"\n"), 7 * pi / 6);
  EXPECT_EQ(phi_x("phi_deg = 210\n"), 7 * pi / 6);
  EXPECT_EQ(phi_x("phi = \"pi\"\n"), pi);
  EXPECT_EQ(phi_x("phi = \"+pi/6\"\n"), pi / 6);
  EXPECT_EQ(phi_x("phi_deg = 45\n"), pi / 4);
  EXPECT_EQ(phi_x("phi_deg = 60\n"), pi / 3);
  EXPECT_EQ(phi_x("phi_deg = -90\n"), -pi / 2);
  EXPECT_EQ(phi_x("phi_deg = 135\n"), phi_x("phi = \"3*pi/4\"\n"));
  EXPECT_EQ(phi_x("phi_deg = 270.0\n"), 3 * pi / 2);
  EXPECT_EQ(phi_x("phi_deg = 22.5\n"), 22.5 * pi / 180);
  EXPECT_EQ(phi_x("phi_deg = 0\n"), 0.0);
  EXPECT_EQ(phi_x("phi = 0.7853981633974483\n"), pi / 4); // a number is radians, as before
  const c2::Scene h = c2::parse_scene(
      "[system]\nmu_k = 0.1\n[forcing.y]\nharmonics = [{beta = 1, Omega = 1, phi_deg = 90}, "
      "{beta = 1, Omega = 2, phi = \"-pi/4\"}]\n",
      "v.toml");
  EXPECT_EQ(h.forcing.y.harmonics().at(0).phi, pi / 2);
  EXPECT_EQ(h.forcing.y.harmonics().at(1).phi, -pi / 4);
}

TEST(PaperVocabulary, OtherAngleTextIsRefusedWithTheAllowedForms) {
  const std::string base = "[system]\nmu_k = 0.1\n[forcing.x]\nbeta = 1\nOmega = 1\n";
  for (const char* bad : {"pi/0", "pi/4.0", "quarter", "4/pi", "pi*3", "0.25pi", "", "pi/-4",
                          "0*pi", "pi / 4 rad", "PI/4", "pi/12345678901", "--pi"}) {
    const std::string e = error_text(base + "phi = \"" + bad + "\"\n");
    EXPECT_EQ(e.rfind("forcing.x.phi | ", 0), 0u) << bad << ": " << e;
    EXPECT_NE(e.find("not a multiple of pi; must be a finite number of radians with magnitude <= "
                     "1e12, or a string N*pi/M such as \"pi/4\""),
              std::string::npos)
        << e;
  }
  EXPECT_EQ(error_text(base + "phi = 0.1\nphi_deg = 5\n").rfind("forcing.x.phi_deg | ", 0), 0u);
  EXPECT_NE(error_text(base + "phi_deg = nan\n").find("forcing.x.phi_deg = nan: must be a finite"),
            std::string::npos);
  EXPECT_NE(error_text(base + "phi_deg = \"45\"\n").find("wrong type (a string)"),
            std::string::npos);
  EXPECT_NE(error_text(base + "phi = true\n").find("forcing.x.phi = true: wrong type (a boolean)"),
            std::string::npos);
}
