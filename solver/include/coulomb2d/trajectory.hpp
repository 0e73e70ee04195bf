#pragma once
// Dense output of any solution: on each interval between two samples, the quintic Hermite
// polynomial through (x, x', x'') at both ends, per coordinate. Exact to O(h^6) for a smooth
// motion; it never interpolates across a switch (two samples with the same t).
#include <cstddef>

#include "coulomb2d/solution.hpp"

namespace coulomb2d {

/// Index i of the interval [samples[i].t, samples[i+1].t] that holds t (clamped to the ends);
/// at a switch time, the interval after the switch.
std::size_t interval_index(const Solution&, double t);
/// The state at time t (the recorded range only).
State interpolate(const Solution&, double t);
/// The state and acceleration at t inside the interval i.
State interpolate_in(const Sample& a, const Sample& b, double t);
Vec2 acceleration_in(const Sample& a, const Sample& b, double t);

} // namespace coulomb2d
