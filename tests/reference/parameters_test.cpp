// Admissible parameters: the messages the command line relies on name the offending parameter.
#include "coulomb2d/reference/parameters.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cr = coulomb2d::reference;

TEST(Parameters, ValidateNamesTheFirstBadParameter) {
  EXPECT_EQ(cr::validate({1.0, 0.7, 0.5, 0.3, 0.3}), "");
  EXPECT_EQ(cr::validate({0.0, 0.7, 0.0, 0.0, 0.0}), "");
  EXPECT_NE(cr::validate({-1.0, 0.7, 0.5, 0.3, 0.3}).find("beta"), std::string::npos);
  EXPECT_NE(cr::validate({1.0, 0.0, 0.5, 0.3, 0.3}).find("Omega"), std::string::npos);
  EXPECT_NE(cr::validate({1.0, NAN, 0.5, 0.3, 0.3}).find("Omega"), std::string::npos);
  EXPECT_NE(cr::validate({1.0, 0.7, -0.1, 0.3, 0.3}).find("xi"), std::string::npos);
  EXPECT_NE(cr::validate({1.0, 0.7, 0.5, -0.3, 0.3}).find("mu_k"), std::string::npos);
  EXPECT_NE(cr::validate({1.0, 0.7, 0.5, 0.3, 0.2}).find("mu_s"), std::string::npos);
  EXPECT_NE(cr::validate({1.0, 0.7, 0.5, 0.3, INFINITY}).find("mu_s"), std::string::npos);
}
