// The forcing F(t) = sum beta cos(Omega t + phi) of one axis, and the common period.
#include "coulomb2d/forcing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace coulomb2d {

double AxisForcing::value(double t) const {
  double F = 0.0;
  for (const Harmonic& h : harmonics_) F += h.beta * std::cos(h.Omega * t + h.phi);
  return F;
}

double AxisForcing::rate(double t) const {
  double dF = 0.0;
  for (const Harmonic& h : harmonics_) dF -= h.beta * h.Omega * std::sin(h.Omega * t + h.phi);
  return dF;
}

bool AxisForcing::unforced() const {
  return std::all_of(harmonics_.begin(), harmonics_.end(),
                     [](const Harmonic& h) { return h.beta == 0.0; });
}

double AxisForcing::amplitude_bound() const {
  double b = 0.0;
  for (const Harmonic& h : harmonics_) b += std::abs(h.beta);
  return b;
}

double AxisForcing::max_frequency() const {
  double w = 0.0;
  for (const Harmonic& h : harmonics_)
    if (h.beta != 0.0) w = std::max(w, std::abs(h.Omega));
  return w;
}

std::vector<double> AxisForcing::frequencies() const {
  std::vector<double> w;
  for (const Harmonic& h : harmonics_)
    if (h.beta != 0.0 && h.Omega != 0.0) w.push_back(std::abs(h.Omega));
  return w;
}

double Forcing::max_frequency() const {
  return std::max(x.max_frequency(), y.max_frequency());
}

namespace {

// The smallest q <= max_q with |r - p/q| <= tol * r for some integer p, by continued fractions.
std::optional<std::pair<long long, long long>> rational(double r, long long max_q, double tol) {
  long long p0 = 0, q0 = 1, p1 = 1, q1 = 0;
  double x = r;
  for (int k = 0; k < 64; ++k) {
    const double a = std::floor(x);
    const long long ai = static_cast<long long>(a);
    const long long p2 = ai * p1 + p0, q2 = ai * q1 + q0;
    if (q2 > max_q) return std::nullopt;
    if (std::abs(r - static_cast<double>(p2) / static_cast<double>(q2)) <= tol * r)
      return std::make_pair(p2, q2);
    p0 = p1;
    q0 = q1;
    p1 = p2;
    q1 = q2;
    const double frac = x - a;
    if (frac <= 0.0) return std::nullopt;
    x = 1.0 / frac;
  }
  return std::nullopt;
}

} // namespace

std::optional<double> common_period(const std::vector<double>& Omegas, int max_cycles) {
  std::vector<double> w;
  for (double o : Omegas)
    if (o != 0.0) w.push_back(std::abs(o));
  if (w.empty()) return std::nullopt;
  // The fundamental frequency w0 with every Omega = n_i w0: find it relative to the smallest.
  const double w_min = *std::min_element(w.begin(), w.end());
  // Each ratio Omega_i / w_min = p_i / q_i; w0 = w_min / lcm(q_i) * gcd over numerators.
  long long lcm_q = 1;
  std::vector<std::pair<long long, long long>> ratios;
  for (double o : w) {
    auto pq = rational(o / w_min, max_cycles, 1e-12);
    if (!pq) return std::nullopt;
    ratios.push_back(*pq);
    lcm_q = std::lcm(lcm_q, pq->second);
    if (lcm_q > max_cycles) return std::nullopt;
  }
  // w_min = lcm_q * w0' where w0' = w_min / lcm_q; every Omega_i = (p_i * lcm_q / q_i) w0'.
  long long g = 0;
  for (auto [p, q] : ratios) g = std::gcd(g, p * (lcm_q / q));
  const double w0 = w_min / static_cast<double>(lcm_q) * static_cast<double>(g);
  const double T = 2.0 * std::numbers::pi / w0;
  if (T > max_cycles * 2.0 * std::numbers::pi / w_min * (1.0 + 1e-12)) return std::nullopt;
  return T;
}

} // namespace coulomb2d
