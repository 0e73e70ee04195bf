// The map_elliptic scenes where the event solver failed (tests/exact/rotating_threshold_test.cpp
// has the story), mu_s = mu_k exactly, against the independent reference: ~1 min each for the
// reference (its start from rest at |F_in| = mu_k), hence the slow label.
#include <gtest/gtest.h>

#include "../../exact/rotating_threshold.hpp"

namespace coulomb2d {
namespace {

TEST(RotatingThresholdSlow, FailedScenesMeetTheIndependentReference) {
  const test::ThresholdCase cases[] = {
      {"dphi pi/2 - 4.0e-6 (step_underflow at t = 42.389)", 1.5707923320532613, 1.0, 1.0, 5.0},
      {"dphi pi/2 - 2.0e-6 (step_underflow at t = 33.413)", 1.570794329424079, 1.0, 1.0, 4.0},
  };
  for (const auto& c : cases) test::expect_reference_agreement(c);
}

} // namespace
} // namespace coulomb2d
