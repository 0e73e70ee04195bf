// Energy balance over every period of a run (issue 3): work of the forcing = change of kinetic +
// potential energy + viscous dissipation + mu_k x sliding distance, within 1e-9 relative for the
// event solver, on Figs. 6, 7-left and 8. Also reports the solver's counts per period.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "coulomb2d/energy.hpp"
#include "coulomb2d/exact_model.hpp"
#include "coulomb2d/solve.hpp"
#include "helpers.hpp"

namespace coulomb2d {
namespace {

struct Fig {
  const char* name;
  Scene scene;
};

std::vector<Fig> figures() {
  std::vector<Fig> f;
  f.push_back({"fig6", test::exact_scene(1.0, 0.4, 0.4, 0.5, 0.2, 0.0, 0.5, 0.2, test::pi / 4)});
  f.push_back({"fig7-left", test::exact_scene(0.5, 0.4, 0.4, 0.4, 0.3, 0.0, 0.3, 0.2, 0.0)});
  f.push_back({"fig8", test::exact_scene(1.0, 0.4, 0.3, 0.5, 0.5, 0.0, 0.3, 0.7, 0.0)});
  for (Fig& x : f) x.scene.run.periods = 4;
  return f;
}

TEST(Energy, BalanceOverEveryPeriodEventSolver) {
  for (const Fig& f : figures()) {
    const double T = *statistics_period(f.scene);
    exact::EventDiagnostics diag;
    const auto t0 = std::chrono::steady_clock::now();
    const Solution sol = exact::solve_exact_event(f.scene, {}, diag);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_TRUE(sol.ok()) << f.name << ": " << sol.message;
    const double P = f.scene.run.periods;
    std::printf(
        "[counts] %-9s T = %.4f: steps/period %.0f (rejected %.0f, stiff %.0f), "
        "events/period %.2f, time/period %.2f ms; stops %lld, tail + sigma steps/stop %.1f\n",
        f.name, T, static_cast<double>(sol.stats.steps) / P,
        static_cast<double>(sol.stats.rejected) / P, static_cast<double>(diag.stiff_steps) / P,
        static_cast<double>(sol.stats.events) / P, ms / P, static_cast<long long>(diag.stops),
        diag.stops ? static_cast<double>(diag.tail_steps + diag.approach_steps) /
                         static_cast<double>(diag.stops)
                   : 0.0);
    double worst = 0.0;
    for (int k = 0; k < static_cast<int>(P); ++k) {
      const EnergyBalance b = energy_balance(f.scene, sol, k * T, (k + 1) * T);
      worst = std::max(worst, std::abs(b.relative()));
      // 1e-9 relative (issue 3): the integration error (rtol 1e-12) and the dense output's
      // interpolation error (~1e-11 at 64 samples per period) are both well below it
      EXPECT_LT(std::abs(b.relative()), 1e-9)
          << f.name << " period " << k << ": work " << b.work_forcing << " dK " << b.delta_kinetic
          << " dU " << b.delta_potential << " visc " << b.viscous << " fric " << b.friction;
    }
    std::printf("[energy] %-9s max |residual| / scale over %d periods = %.2e\n", f.name,
                static_cast<int>(P), worst);
  }
}

} // namespace
} // namespace coulomb2d
