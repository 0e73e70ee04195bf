// Determinism (issue 8): the same scene gives bit-identical output on reruns, for every model
// and method (no uninitialised state, no dependence on addresses or timing).
#include <gtest/gtest.h>

#include <cstring>
#include <numbers>

#include "coulomb2d/analysis.hpp"
#include "coulomb2d/solve.hpp"

using namespace coulomb2d;

TEST(Determinism, RerunsAreBitIdentical) {
  struct C {
    Model model;
    Method method;
  };
  for (C c : {C{Model::xia, Method::dopri5}, C{Model::xia, Method::rk4},
              C{Model::xia, Method::rosenbrock4}, C{Model::xia_isotropic, Method::dopri5},
              C{Model::exact, Method::event}, C{Model::exact, Method::moreau}}) {
    Scene s;
    s.system = System{.xi_x = 0.5, .xi_y = 0.5, .mu_k = 0.3, .mu_s = 0.4};
    s.forcing.x = AxisForcing::harmonic(0.4, 0.3, 0.0);
    s.forcing.y = AxisForcing::harmonic(0.3, 0.2, 1.0);
    s.run.model = c.model;
    s.run.method = c.method;
    s.run.periods = 1;
    s.run.dt = 1e-2;
    const Solution a = solve(s, {}), b = solve(s, {});
    ASSERT_EQ(a.samples.size(), b.samples.size()) << a.solver;
    for (std::size_t i = 0; i < a.samples.size(); ++i) {
      const Sample &p = a.samples[i], &q = b.samples[i];
      ASSERT_EQ(std::memcmp(&p.t, &q.t, sizeof p.t), 0) << a.solver << " sample " << i;
      ASSERT_EQ(std::memcmp(p.state.data(), q.state.data(), sizeof p.state), 0) << a.solver;
      ASSERT_EQ(std::memcmp(&p.friction, &q.friction, sizeof p.friction), 0) << a.solver;
    }
    ASSERT_EQ(a.events.size(), b.events.size());
    EXPECT_EQ(a.stats.steps, b.stats.steps);
    EXPECT_EQ(a.stats.rhs_calls, b.stats.rhs_calls);
    const Analysis x = analyse(s, a), y = analyse(s, b);
    EXPECT_EQ(std::memcmp(&x.max_abs_x, &y.max_abs_x, sizeof x.max_abs_x), 0);
    EXPECT_EQ(std::memcmp(&x.stick_fraction, &y.stick_fraction, sizeof x.stick_fraction), 0);
  }
}
