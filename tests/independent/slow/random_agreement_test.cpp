// The larger random set of the agreement tests (label slow): 150 random stick-slip scenes
// (random_scenes.hpp, another fixed seed), each compared as in compare.hpp.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "../compare.hpp"
#include "../random_scenes.hpp"

namespace coulomb2d {
namespace {

TEST(ExactAgreementSlow, HundredFiftyRandomStickSlipScenes) {
  std::mt19937_64 rng(42);
  int done = 0;
  for (int drawn = 0; done < 150 && drawn < 600; ++drawn) {
    const Scene s = test::random_scene(rng);
    const auto g = test::expect_agreement(s, "random(42) " + std::to_string(drawn));
    if (g.sticks > 0) ++done;
  }
  EXPECT_EQ(done, 150);
}

} // namespace
} // namespace coulomb2d
