// Recording does not change the computation (issue 17, "Output that scales"): for every solver,
// a run that stores nothing, one that stores every sample, one that streams every sample to a
// sink and one that streams while storing only the last period take the same steps (accepted,
// rejected, f calls, events) to the same final state, bit for bit. The sink receives exactly the
// samples a run with record_from = 0 stores, and a run with record_from = T0 stores those from T0
// on; events and stick intervals before T0 are counted, not stored (all stored with keep_events,
// and no sample with record_from = infinity). (Before: with --out the event
// solver's stiff steps ended on the output grid, 19.5 % more f calls, the final state 4.5e-14 off;
// the 1-D solver scanned the recorded window on the output grid.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "coulomb2d/solve.hpp"

namespace coulomb2d {
namespace {

constexpr double pi = std::numbers::pi;

struct Case {
  std::string name;
  Scene scene;
  double T; // the statistics period
};

Scene scene_of(double xi, double mu_s, double mu_k, Harmonic fx, Harmonic fy, Model model,
               Method method, double periods, double T) {
  Scene s;
  s.system.xi_x = xi;
  s.system.xi_y = xi;
  s.system.mu_s = mu_s;
  s.system.mu_k = mu_k;
  s.forcing.x = AxisForcing({fx});
  s.forcing.y = AxisForcing({fy});
  s.run.model = model;
  s.run.method = method;
  s.run.duration = periods * T;
  return s;
}

std::vector<Case> cases() {
  const double T6 = 2 * pi / 0.2, T8 = 20 * pi, T4 = 2 * pi / 0.7;
  const Harmonic f6x{0.5, 0.2, 0.0}, f6y{0.5, 0.2, pi / 4};
  std::vector<Case> c;
  // Fig. 6 (stiff Radau steps after each breakaway, turning stops) and Fig. 8 (mu_s > mu_k,
  // the sigma approach) in the 2-D event solver, at two tolerances
  c.push_back({"event fig6 rtol 1e-8",
               scene_of(1.0, 0.4, 0.4, f6x, f6y, Model::exact, Method::event, 3, T6), T6});
  c.back().scene.run.rtol = 1e-8;
  c.push_back({"event fig8",
               scene_of(1.0, 0.4, 0.3, {0.5, 0.5, 0.0}, {0.3, 0.7, 0.0}, Model::exact,
                        Method::event, 2, T8),
               T8});
  // Fig. 4's line (collinear: the closed-form 1-D solver)
  c.push_back({"analytic-1d fig4",
               scene_of(0.5, 0.4, 0.4, {0.4, 0.7, 0.0}, {0.2, 0.7, 0.0}, Model::exact,
                        Method::automatic, 6, T4),
               T4});
  c.push_back(
      {"moreau fig6", scene_of(1.0, 0.4, 0.4, f6x, f6y, Model::exact, Method::moreau, 2, T6), T6});
  c.back().scene.run.dt = 1e-2;
  for (Method m : {Method::dopri5, Method::rk4, Method::rosenbrock4}) {
    c.push_back({"xia/" + std::string(to_string(m)) + " fig6",
                 scene_of(1.0, 0.4, 0.4, f6x, f6y, Model::xia, m, 2, T6), T6});
    c.back().scene.run.alpha = 1e2;
    c.back().scene.run.dt = 1e-2;
  }
  return c;
}

bool same_bits(const State& a, const State& b) {
  return std::memcmp(&a, &b, sizeof(State)) == 0;
}

bool same_sample(const Sample& a, const Sample& b) {
  return std::memcmp(&a.t, &b.t, sizeof(double)) == 0 && same_bits(a.state, b.state) &&
         a.accel.x == b.accel.x && a.accel.y == b.accel.y && a.friction.x == b.friction.x &&
         a.friction.y == b.friction.y &&
         (a.theta == b.theta || (std::isnan(a.theta) && std::isnan(b.theta))) && a.mode == b.mode;
}

void expect_same_computation(const Solution& a, const Solution& b, const std::string& what) {
  EXPECT_EQ(a.status, b.status) << what;
  EXPECT_EQ(a.solver, b.solver) << what;
  EXPECT_EQ(a.stats.steps, b.stats.steps) << what;
  EXPECT_EQ(a.stats.rejected, b.stats.rejected) << what;
  EXPECT_EQ(a.stats.rhs_calls, b.stats.rhs_calls) << what;
  EXPECT_EQ(a.stats.events, b.stats.events) << what;
  EXPECT_EQ(a.stats.stick_intervals, b.stats.stick_intervals) << what;
  EXPECT_EQ(a.t_end, b.t_end) << what;
  EXPECT_TRUE(same_bits(a.final_state, b.final_state))
      << what << ": final x " << a.final_state[ix] << " vs " << b.final_state[ix] << ", diff "
      << a.final_state[ix] - b.final_state[ix];
}

TEST(Recording, DoesNotChangeTheComputation) {
  for (const Case& c : cases()) {
    SolveOptions none;
    none.record_from = std::numeric_limits<double>::infinity();
    const Solution bare = solve(c.scene, none);
    ASSERT_TRUE(bare.ok()) << c.name << ": " << bare.message;
    EXPECT_TRUE(bare.samples.empty() || bare.solver.rfind("xia", 0) == 0) << c.name;

    const Solution all = solve(c.scene, {}); // record_from = 0: everything stored

    std::vector<Sample> streamed;
    SolveOptions streaming;
    streaming.record_from = std::numeric_limits<double>::infinity();
    streaming.sink = [&](const Sample& s) { streamed.push_back(s); };
    const Solution streamed_run = solve(c.scene, streaming);

    std::vector<Sample> streamed2;
    SolveOptions window;
    window.record_from = run_duration(c.scene) - c.T;
    window.sink = [&](const Sample& s) { streamed2.push_back(s); };
    const Solution windowed = solve(c.scene, window);

    expect_same_computation(bare, all, c.name + ": stored");
    expect_same_computation(bare, streamed_run, c.name + ": streamed");
    expect_same_computation(bare, windowed, c.name + ": streamed, last period stored");
    EXPECT_TRUE(same_bits(all.final_state, all.samples.back().state)) << c.name;

    // the stream is the stored trajectory, sample for sample
    ASSERT_EQ(streamed.size(), all.samples.size()) << c.name;
    std::size_t differ = 0;
    for (std::size_t i = 0; i < streamed.size(); ++i)
      if (!same_sample(streamed[i], all.samples[i]) || !same_sample(streamed2[i], streamed[i]))
        ++differ;
    EXPECT_EQ(differ, 0u) << c.name;

    // the window: the stored samples from record_from on, the events there, the stick
    // intervals that end there; all counted
    // (Xia's recorder keeps the step before record_from too: the window's first interval)
    std::size_t first = 0;
    while (first < all.samples.size() && all.samples[first].t < window.record_from) ++first;
    if (first > 0 && !windowed.samples.empty() && windowed.samples[0].t < window.record_from)
      --first;
    ASSERT_EQ(windowed.samples.size(), all.samples.size() - first) << c.name;
    for (std::size_t i = 0; i < windowed.samples.size(); ++i)
      ASSERT_TRUE(same_sample(windowed.samples[i], all.samples[first + i])) << c.name << " " << i;
    std::size_t events = 0, sticks = 0;
    for (const Event& e : all.events) events += e.t >= window.record_from;
    for (const StickInterval& s : all.stick_intervals) sticks += s.end >= window.record_from;
    EXPECT_EQ(windowed.events.size(), events) << c.name;
    EXPECT_EQ(windowed.stick_intervals.size(), sticks) << c.name;
    // keep_events: every event and stick interval stored, no sample, the same computation
    SolveOptions events_only;
    events_only.record_from = std::numeric_limits<double>::infinity();
    events_only.keep_events = true;
    const Solution kept = solve(c.scene, events_only);
    expect_same_computation(bare, kept, c.name + ": events kept");
    if (kept.exact_stick) { // (the exact solvers; Xia's models have no events)
      EXPECT_TRUE(kept.samples.empty()) << c.name;
      ASSERT_EQ(kept.events.size(), all.events.size()) << c.name;
      for (std::size_t i = 0; i < kept.events.size(); ++i)
        EXPECT_TRUE(kept.events[i].kind == all.events[i].kind &&
                    kept.events[i].t == all.events[i].t &&
                    kept.events[i].position.x == all.events[i].position.x &&
                    kept.events[i].position.y == all.events[i].position.y)
            << c.name << " event " << i;
      ASSERT_EQ(kept.stick_intervals.size(), all.stick_intervals.size()) << c.name;
      for (std::size_t i = 0; i < kept.stick_intervals.size(); ++i)
        EXPECT_TRUE(kept.stick_intervals[i].begin == all.stick_intervals[i].begin &&
                    kept.stick_intervals[i].end == all.stick_intervals[i].end)
            << c.name << " stick interval " << i;
    }
    EXPECT_EQ(all.stats.events, static_cast<std::int64_t>(all.events.size())) << c.name;
    EXPECT_EQ(all.stats.stick_intervals, static_cast<std::int64_t>(all.stick_intervals.size()))
        << c.name;
    std::printf("[recording] %-22s %7lld steps, %8lld f calls (+%lld for output), %zu samples, "
                "%lld events (%zu in the last period)\n",
                c.name.c_str(), static_cast<long long>(bare.stats.steps),
                static_cast<long long>(bare.stats.rhs_calls),
                static_cast<long long>(all.stats.output_calls), all.samples.size(),
                static_cast<long long>(all.stats.events), windowed.events.size());
  }
}

} // namespace
} // namespace coulomb2d
