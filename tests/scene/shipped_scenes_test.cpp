// The scenes the repository ships (examples/, reproductions/scenes/) read without error and
// name their model; the worked example of docs/scene-files.md ("Physical quantities") holds
// the numbers the conversion gives.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "coulomb2d/scene_file.hpp"

namespace c2 = coulomb2d;
namespace fs = std::filesystem;

TEST(ShippedScenes, ReadAndNameTheirModel) {
  int n = 0;
  for (const char* dir : {"examples", "reproductions/scenes"})
    for (const auto& f : fs::directory_iterator(fs::path(COULOMB2D_SOURCE_DIR) / dir)) {
      if (f.path().extension() != ".toml") continue;
      SCOPED_TRACE(f.path().string());
      ++n;
      EXPECT_NO_THROW(c2::read_scene(f.path()));
      std::ifstream in(f.path());
      std::stringstream text;
      text << in.rdbuf();
      EXPECT_NE(text.str().find("\nmodel = \""), std::string::npos) << "names no run.model";
    }
  EXPECT_GE(n, 10);
}

TEST(ShippedScenes, PhysicalUnitsExampleIsTheConversion) {
  // m, k, c, N, F0, omega as in the example's comments; Eq. (9) with its erratum:
  // Omega = omega sqrt(m/k), xi = c / sqrt(k m), beta = F0 / N, x_s = k x / N.
  const double m = 2, k = 800, c = 8, N = 2 * 9.81, F0x = 10, F0y = 5, omega = 10, x0 = 1e-3;
  const c2::Scene s =
      c2::read_scene(fs::path(COULOMB2D_SOURCE_DIR) / "examples" / "physical_units.toml");
  EXPECT_DOUBLE_EQ(s.system.xi_x, c / std::sqrt(k * m));
  EXPECT_DOUBLE_EQ(s.forcing.x.harmonics().at(0).Omega, omega * std::sqrt(m / k));
  EXPECT_DOUBLE_EQ(s.forcing.x.harmonics().at(0).beta, F0x / N);
  EXPECT_DOUBLE_EQ(s.forcing.y.harmonics().at(0).beta, F0y / N);
  EXPECT_EQ(s.forcing.y.harmonics().at(0).phi, std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(s.start[c2::ix], k * x0 / N);
  EXPECT_EQ(s.system.mu_k, 0.3);
  EXPECT_EQ(s.system.mu_s, 0.35);
}
