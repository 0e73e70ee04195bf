#pragma once
// The model flows behind period_map (period_map.cpp dispatches): one function per model.
#include "coulomb2d/orbits/period_map.hpp"

namespace coulomb2d::orbits::detail {

struct FlowTolerances {
  double rtol = 1e-12;
  double atol = 1e-14;
  bool jacobian = true;
};

/// The exact law in 2-D: slides in t (Radau IIA), approaches to a turning stop in sigma with the
/// polar velocity, stops extrapolated, stick phases and breakaways (exact_flow.cpp).
PeriodMapResult exact_flow_2d(const Scene&, double t0, const State& s, double duration,
                              const FlowTolerances&);
/// The exact law on the line d of a collinear scene: the 1-D solver's closed-form slides and the
/// in-line monodromy from exp(A tau) and saltation matrices (line_flow.cpp).
PeriodMapResult exact_flow_line(const Scene&, Vec2 d, double t0, const State& s, double duration,
                                const FlowTolerances&);
/// Xia's models: Radau IIA with the analytic Jacobian (xia_flow.cpp).
PeriodMapResult xia_flow(const Scene&, double t0, const State& s, double duration,
                         const FlowTolerances&);

} // namespace coulomb2d::orbits::detail
