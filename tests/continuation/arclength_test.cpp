// The pseudo-arclength core on smooth toy problems whose folds, label changes and test-function
// zeros are known in closed form. The frequency responses of this system have no fold (the
// circle's radius solves a quadratic with one positive root for every Omega, Den Hartog's X0 is
// single-valued: docs/continuation.md), so the fold logic is checked here.
#include <gtest/gtest.h>

#include <cmath>

#include "coulomb2d/continuation/arclength.hpp"

namespace coulomb2d::continuation {
namespace {

// The toy problems' common parts: one unknown, a residual tolerance of 1e-13, an observation
// without label or tests.
class ScalarProblem : public Problem {
public:
  int dimension() const override { return 1; }
  double residual_tolerance(const Vector&, double) const override { return 1e-13; }
  Observation observe(const Vector&, double) override {
    Observation o;
    o.ok = true;
    return o;
  }
};

// The S curve u^3 - 3u - p = 0: folds at (u, p) = (-1, 2) and (1, -2). Label: u > 0.5 (changes
// at p = 0.125 - 1.5 = -1.375); test: u (zero at p = 0).
class SCurve : public ScalarProblem {
public:
  Evaluation evaluate(const Vector& u, double p, Derivatives d) override {
    ++calls;
    Evaluation e;
    e.ok = true;
    e.residual = {u[0] * u[0] * u[0] - 3.0 * u[0] - p};
    if (d != Derivatives::none) e.jacobian = {3.0 * u[0] * u[0] - 3.0, -1.0};
    return e;
  }
  Observation observe(const Vector& u, double) override {
    Observation o;
    o.ok = true;
    o.label = u[0] > 0.5 ? 1 : 0;
    o.tests = {u[0]};
    return o;
  }
  int calls = 0;
};

TEST(Arclength, PassesBothFoldsOfTheSCurveAndRefinesThem) {
  SCurve s;
  Options o;
  o.from = -3.0;
  o.to = 3.0;
  o.ds_max = 0.2;
  const Branch b = continue_branch(s, {-2.1038034027355366}, o);
  ASSERT_TRUE(b.complete) << b.message;
  EXPECT_EQ(b.points.back().p, 3.0);
  EXPECT_GT(b.points.back().u[0], 1.0); // the upper branch
  for (const BranchPoint& p : b.points)
    EXPECT_LE(std::abs(p.u[0] * p.u[0] * p.u[0] - 3.0 * p.u[0] - p.p), 1e-13);
  std::vector<const SpecialPoint*> folds, labels, tests;
  for (const SpecialPoint& sp : b.special)
    (sp.kind == SpecialKind::fold    ? folds
     : sp.kind == SpecialKind::label ? labels
                                     : tests)
        .push_back(&sp);
  ASSERT_EQ(folds.size(), 2u);
  EXPECT_NEAR(folds[0]->p, 2.0, 1e-8);
  EXPECT_NEAR(folds[1]->p, -2.0, 1e-8);
  EXPECT_LE(folds[0]->bracket, 1e-8);
  ASSERT_EQ(labels.size(), 1u);
  EXPECT_NEAR(labels[0]->p, -1.375, 1e-8);
  ASSERT_EQ(tests.size(), 1u);
  EXPECT_NEAR(tests[0]->p, 0.0, 1e-8);
  for (const SpecialPoint* sp : {folds[0], folds[1], labels[0], tests[0]})
    EXPECT_TRUE(sp->resolved) << sp->message;
}

// u^2 = 1 - p: a fold at p = 1, after which the branch (u < 0) returns towards p = from: not
// complete, and it says so.
class Parabola : public ScalarProblem {
public:
  Evaluation evaluate(const Vector& u, double p, Derivatives d) override {
    Evaluation e;
    e.ok = true;
    e.residual = {u[0] * u[0] - (1.0 - p)};
    if (d != Derivatives::none) e.jacobian = {2.0 * u[0], 1.0};
    return e;
  }
};

TEST(Arclength, ABranchThatTurnsBackIsNotComplete) {
  Parabola q;
  Options o;
  o.from = 0.0;
  o.to = 2.0;
  o.ds_max = 0.1;
  const Branch b = continue_branch(q, {1.0}, o);
  EXPECT_FALSE(b.complete);
  EXPECT_NE(b.message.find("turned back"), std::string::npos) << b.message;
  ASSERT_EQ(b.special.size(), 1u);
  EXPECT_EQ(b.special[0].kind, SpecialKind::fold);
  EXPECT_NEAR(b.special[0].p, 1.0, 1e-8);
  EXPECT_LT(b.points.back().u[0], 0.0);
}

// A problem that fails beyond p = 0.5 (as an orbit that ceases to exist): the branch stops there
// with the reason, never reaching `to`.
class Ends : public ScalarProblem {
public:
  Evaluation evaluate(const Vector& u, double p, Derivatives d) override {
    Evaluation e;
    if (p > 0.5) {
      e.message = "no solution here";
      return e;
    }
    e.ok = true;
    e.residual = {u[0] - p};
    if (d != Derivatives::none) e.jacobian = {1.0, -1.0};
    return e;
  }
};

TEST(Arclength, ABranchThatEndsSaysWhereAndWhy) {
  Ends q;
  Options o;
  o.from = 0.0;
  o.to = 1.0;
  o.ds_max = 0.1;
  const Branch b = continue_branch(q, {0.0}, o);
  EXPECT_FALSE(b.complete);
  EXPECT_NE(b.message.find("no solution here"), std::string::npos) << b.message;
  EXPECT_LE(b.points.back().p, 0.5);
  EXPECT_GT(b.points.back().p, 0.49); // the step halved down to ds_min before giving up
}

} // namespace
} // namespace coulomb2d::continuation
