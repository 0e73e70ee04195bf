// The forcing F(t) = sum beta cos(Omega t + phi) of one axis, and the common period.
#include "coulomb2d/forcing.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

namespace coulomb2d {

std::optional<Series::Problem> Series::problem(const std::vector<double>& t,
                                               const std::vector<double>& F,
                                               Interpolation interpolation) {
  if (t.size() != F.size()) return Problem{0, "the times and the values differ in number"};
  if (t.size() < 2) return Problem{0, "a series needs at least two samples"};
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i])) return Problem{i, "the time is not a finite number"};
    if (!std::isfinite(F[i])) return Problem{i, "the value is not a finite number"};
    if (i > 0 && t[i] < t[i - 1]) return Problem{i, "the time decreases (times must not decrease)"};
    if (i > 0 && interpolation == Interpolation::cubic && t[i] == t[i - 1])
      return Problem{i, "the time repeats (cubic interpolation needs increasing times; a step of "
                        "F, a repeated time, needs linear interpolation)"};
    if (i > 1 && t[i] == t[i - 1] && t[i - 1] == t[i - 2])
      return Problem{i, "the time appears three times (a step of F repeats it once)"};
  }
  if (t.front() == t.back()) return Problem{t.size() - 1, "the series spans no time"};
  return std::nullopt;
}

namespace {
std::string number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}
} // namespace

Series::Series(std::vector<double> t, std::vector<double> F, Interpolation interpolation,
               Extension extension)
    : t_(std::move(t)), F_(std::move(F)), interpolation_(interpolation), extension_(extension) {
  if (const auto p = problem(t_, F_, interpolation_))
    throw std::invalid_argument(
        "sample " + std::to_string(p->index + 1) +
        (p->index < t_.size() ? " (t = " + number(t_[p->index]) + ")" : std::string()) + ": " +
        p->why);
  if (interpolation_ == Interpolation::cubic) {
    // Natural cubic spline: M_0 = M_n = 0, and for the inner knots
    // h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (d_i - d_{i-1}), d_i = dF_i / h_i
    // (Thomas algorithm on the tridiagonal system).
    const std::size_t n = t_.size();
    M_.assign(n, 0.0);
    if (n > 2) {
      std::vector<double> c(n, 0.0), r(n, 0.0);
      for (std::size_t i = 1; i + 1 < n; ++i) {
        const double h0 = t_[i] - t_[i - 1], h1 = t_[i + 1] - t_[i];
        const double rhs = 6.0 * ((F_[i + 1] - F_[i]) / h1 - (F_[i] - F_[i - 1]) / h0);
        const double b = 2.0 * (h0 + h1) - h0 * c[i - 1];
        c[i] = h1 / b;
        r[i] = (rhs - h0 * r[i - 1]) / b;
      }
      for (std::size_t i = n - 2; i >= 1; --i) M_[i] = r[i] - c[i] * M_[i + 1];
    }
  }
}

std::string_view to_string(Series::Extension e) {
  switch (e) {
  case Series::Extension::none:
    return "none";
  case Series::Extension::hold:
    return "hold";
  case Series::Extension::zero:
    return "zero";
  case Series::Extension::periodic:
    return "periodic";
  }
  return "?";
}

std::size_t Series::interval(double t) const {
  // The interval [t_i, t_{i+1}] of positive length holding t; right-continuous at a step.
  auto it = std::upper_bound(t_.begin(), t_.end(), t);
  std::size_t i = it == t_.begin() ? 0 : static_cast<std::size_t>(it - t_.begin()) - 1;
  if (i >= t_.size() - 1) i = t_.size() - 2;
  while (i > 0 && t_[i + 1] == t_[i]) --i; // at the very end after a step
  return i;
}

double Series::wrap(double t) const {
  // t_0 + ((t - t_0) mod P) in [t_0, t_n); fmod is exact, the two subtractions round.
  const double P = t_.back() - t_.front();
  double r = std::fmod(t - t_.front(), P);
  if (r < 0) r += P;
  const double w = t_.front() + r;
  return w < t_.back() ? w : t_.front();
}

double Series::inside(double t) const {
  if (t <= t_.front()) return F_.front();
  if (t >= t_.back()) return F_.back();
  const std::size_t i = interval(t);
  const double h = t_[i + 1] - t_[i], a = (t_[i + 1] - t) / h, b = (t - t_[i]) / h;
  double F = a * F_[i] + b * F_[i + 1];
  if (interpolation_ == Interpolation::cubic)
    F += ((a * a * a - a) * M_[i] + (b * b * b - b) * M_[i + 1]) * h * h / 6.0;
  return F;
}

double Series::inside_rate(double t) const {
  if (t < t_.front() || t > t_.back()) return 0.0;
  const std::size_t i = interval(t);
  const double h = t_[i + 1] - t_[i], a = (t_[i + 1] - t) / h, b = (t - t_[i]) / h;
  double dF = (F_[i + 1] - F_[i]) / h;
  if (interpolation_ == Interpolation::cubic)
    dF += (-(3 * a * a - 1) * M_[i] + (3 * b * b - 1) * M_[i + 1]) * h / 6.0;
  return dF;
}

double Series::value(double t) const {
  if (extension_ == Extension::zero && (t < t_.front() || t > t_.back())) return 0.0;
  // Periodic: right-continuous at the joins, so F(t_n) = F_0 as at every later join.
  if (extension_ == Extension::periodic && (t < t_.front() || t >= t_.back()))
    return inside(wrap(t));
  return inside(t); // none and hold: the end values hold
}

double Series::rate(double t) const {
  if (extension_ == Extension::periodic && (t < t_.front() || t >= t_.back()))
    return inside_rate(wrap(t));
  return inside_rate(t);
}

double Series::next_breakpoint(double t) const {
  const auto first_after = [&](double x) -> std::size_t {
    return static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), x) - t_.begin());
  };
  if (extension_ != Extension::periodic || t < t_.front()) {
    const std::size_t i = first_after(t);
    return i < t_.size() ? t_[i] : std::numeric_limits<double>::infinity();
  }
  // The repeat k that holds t: its sample times are t_i + k P.
  const double P = t_.back() - t_.front();
  double k = std::floor((t - t_.front()) / P);
  for (int attempt = 0; attempt < 3; ++attempt, k += 1.0) {
    const double shift = k * P;
    for (std::size_t i = first_after(t - shift); i < t_.size(); ++i)
      if (t_[i] + shift > t) return t_[i] + shift; // rounding: check the sum itself
  }
  return std::numeric_limits<double>::infinity(); // unreachable for finite t
}

double Series::amplitude_bound() const {
  double m = 0.0;
  for (double F : F_) m = std::max(m, std::abs(F));
  if (interpolation_ == Interpolation::cubic) {
    // Sample each interval at 65 points; between samples delta = h/64 apart a function with
    // |F''| <= K exceeds the larger sample by at most K delta^2 / 8. On a spline interval F'' is
    // linear between M_i and M_{i+1}, so K = max(|M_i|, |M_{i+1}|): the sum is an upper bound.
    for (std::size_t i = 0; i + 1 < t_.size(); ++i) {
      const double h = t_[i + 1] - t_[i], delta = h / 64.0;
      double sampled = 0.0;
      for (int k = 0; k <= 64; ++k)
        sampled = std::max(sampled, std::abs(inside(t_[i] + delta * k)));
      const double K = std::max(std::abs(M_[i]), std::abs(M_[i + 1]));
      m = std::max(m, sampled + K * delta * delta / 8.0);
    }
  }
  return m;
}

double Series::min_spacing() const {
  double h = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < t_.size(); ++i)
    if (t_[i + 1] > t_[i]) h = std::min(h, t_[i + 1] - t_[i]);
  return h;
}

double AxisForcing::value(double t) const {
  double F = series_ ? series_->value(t) : 0.0;
  for (const Harmonic& h : harmonics_) F += h.beta * std::cos(h.Omega * t + h.phi);
  return F;
}

void AxisForcing::cache_phase() {
  if (!harmonics_.empty()) {
    cos_phi_ = std::cos(harmonics_[0].phi);
    sin_phi_ = std::sin(harmonics_[0].phi);
  }
}

namespace {
/// Both axes single harmonic terms of one frequency (Figs. 3-6 and 8, the circle): one sincos
/// of Omega t serves both, cos(Omega t + phi) = cos(Omega t) cos(phi) - sin(Omega t) sin(phi)
/// (a few ulp from std::cos of the sum; the forcing is half the cost of the exact model's
/// right-hand side, and this halves that half).
const Harmonic* shared_term(const AxisForcing& x, const AxisForcing& y) {
  const Harmonic* hx = x.single_term();
  const Harmonic* hy = y.single_term();
  return hx && hy && hx->Omega == hy->Omega ? hx : nullptr;
}
} // namespace

Vec2 Forcing::value(double t) const {
  if (const Harmonic* h = shared_term(x, y)) {
    const double c = std::cos(h->Omega * t), s = std::sin(h->Omega * t);
    const Harmonic &hx = x.harmonics()[0], &hy = y.harmonics()[0];
    return {hx.beta * (c * x.cos_phi() - s * x.sin_phi()),
            hy.beta * (c * y.cos_phi() - s * y.sin_phi())};
  }
  return {x.value(t), y.value(t)};
}

Vec2 Forcing::rate(double t) const {
  if (const Harmonic* h = shared_term(x, y)) {
    const double c = std::cos(h->Omega * t), s = std::sin(h->Omega * t);
    const Harmonic &hx = x.harmonics()[0], &hy = y.harmonics()[0];
    return {-hx.beta * hx.Omega * (s * x.cos_phi() + c * x.sin_phi()),
            -hy.beta * hy.Omega * (s * y.cos_phi() + c * y.sin_phi())};
  }
  return {x.rate(t), y.rate(t)};
}

double AxisForcing::rate(double t) const {
  double dF = series_ ? series_->rate(t) : 0.0;
  for (const Harmonic& h : harmonics_) dF -= h.beta * h.Omega * std::sin(h.Omega * t + h.phi);
  return dF;
}

bool AxisForcing::unforced() const {
  if (series_) return false;
  return std::all_of(harmonics_.begin(), harmonics_.end(),
                     [](const Harmonic& h) { return h.beta == 0.0; });
}

double AxisForcing::amplitude_bound() const {
  double b = series_ ? series_->amplitude_bound() : 0.0;
  for (const Harmonic& h : harmonics_) b += std::abs(h.beta);
  return b;
}

double AxisForcing::max_frequency() const {
  double w = series_ ? std::numbers::pi / series_->min_spacing() : 0.0;
  for (const Harmonic& h : harmonics_)
    if (h.beta != 0.0) w = std::max(w, std::abs(h.Omega));
  return w;
}

const std::vector<double>& AxisForcing::breakpoints() const {
  static const std::vector<double> none;
  return series_ ? series_->times() : none;
}

double AxisForcing::next_breakpoint(double t) const {
  return series_ ? series_->next_breakpoint(t) : std::numeric_limits<double>::infinity();
}

double Forcing::next_breakpoint(double t) const {
  return std::min(x.next_breakpoint(t), y.next_breakpoint(t));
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
