// solve() refuses an invalid scene with the scene reader's own error, before any work.
#include <gtest/gtest.h>

#include <string>

#include "coulomb2d/scene_file.hpp"
#include "coulomb2d/solve.hpp"

namespace c2 = coulomb2d;

TEST(Solve, RefusesAnInvalidSceneWithTheReadersError) {
  c2::Scene s;
  s.system = c2::System{.xi_x = 1.0, .xi_y = 1.0, .mu_k = 0.4};
  s.forcing.x = c2::AxisForcing::harmonic(0.5, 0.2, 0.0);
  s.run.periods = 1;
  EXPECT_TRUE(c2::solve(s).ok());
  s.system.mu_k = 0.5; // mu_s stays 0.4: below mu_k
  try {
    c2::solve(s);
    FAIL() << "solved an invalid scene";
  } catch (const c2::SceneError& e) {
    EXPECT_EQ(e.key(), "system.mu_s");
    EXPECT_EQ(
        std::string(e.what()),
        "<scene>: system.mu_s = 0.4: must be a finite number >= mu_k (0.5) and <= 1e12; static "
        "friction is never below kinetic friction");
  }
  s.system.mu_s = 0.5;
  s.run.alpha = -1;
  s.source = "built.toml";
  try {
    c2::solve(s);
    FAIL();
  } catch (const c2::SceneError& e) {
    EXPECT_EQ(std::string(e.what()),
              "built.toml: run.alpha = -1: must be a finite number > 0 and <= 1e12");
  }
}
