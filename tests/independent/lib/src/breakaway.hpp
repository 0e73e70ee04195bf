#pragma once
// The breakaway of a stuck mass (docs/physics.md, "The exact isotropic Coulomb law"): the first
// time the input force at rest, |F(t) - q|, rises above static friction mu_s.
#include <cstdint>
#include <optional>

#include "harmonic_forcing.hpp"

namespace coulomb2d::independent::detail {

/// The first upcrossing in (t0, t1] of g(t) = |F(t) - q|^2 - mu_s^2 above 64 eps mu_s^2 (a touch
/// at round-off is no breakaway), returned on the side g >= 0; nullopt when the mass stays stuck.
/// g is sampled every 1/(16 Omega_max); an interval [a, b] may hold an excursion only when
/// max(g(a), g(b)) + M (b - a)^2/8 > margin, with M >= |g''| = 2 |F'|^2 + 2 (F - q).F'' bounded
/// from the harmonic sums; such intervals are halved, left half first, down to 1e-13 of the
/// sampling step, so the first excursion is found whatever its width. `calls` counts g.
std::optional<double> breakaway_time(const HarmonicForcing&, double qx, double qy, double mu_s,
                                     double t0, double t1, std::int64_t& calls);

} // namespace coulomb2d::independent::detail
