// The forcing F(t) = sum beta cos(Omega t + phi) of one axis, and the common period.
#include "coulomb2d/forcing.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>

namespace coulomb2d {

Series::Series(std::vector<double> t, std::vector<double> F, Interpolation interpolation)
    : t_(std::move(t)), F_(std::move(F)), interpolation_(interpolation) {
  if (t_.size() != F_.size() || t_.size() < 2)
    throw std::invalid_argument("a series needs at least two (t, F) rows");
  for (std::size_t i = 0; i < t_.size(); ++i) {
    if (!std::isfinite(t_[i]) || !std::isfinite(F_[i]))
      throw std::invalid_argument("non-finite value in row " + std::to_string(i + 1));
    if (i > 0 &&
        (t_[i] < t_[i - 1] || (interpolation_ == Interpolation::cubic && t_[i] == t_[i - 1])))
      throw std::invalid_argument("times must " +
                                  std::string(interpolation_ == Interpolation::cubic
                                                  ? "increase strictly (cubic)"
                                                  : "not decrease") +
                                  ": row " + std::to_string(i + 1));
    if (i > 1 && t_[i] == t_[i - 1] && t_[i - 1] == t_[i - 2])
      throw std::invalid_argument("a time appears three times: row " + std::to_string(i + 1));
  }
  if (t_.front() == t_.back()) throw std::invalid_argument("the series spans no time");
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

std::size_t Series::interval(double t) const {
  // The interval [t_i, t_{i+1}] of positive length holding t; right-continuous at a step.
  auto it = std::upper_bound(t_.begin(), t_.end(), t);
  std::size_t i = it == t_.begin() ? 0 : static_cast<std::size_t>(it - t_.begin()) - 1;
  if (i >= t_.size() - 1) i = t_.size() - 2;
  while (i > 0 && t_[i + 1] == t_[i]) --i; // at the very end after a step
  return i;
}

double Series::value(double t) const {
  if (t <= t_.front()) return F_.front();
  if (t >= t_.back()) return F_.back();
  const std::size_t i = interval(t);
  const double h = t_[i + 1] - t_[i], a = (t_[i + 1] - t) / h, b = (t - t_[i]) / h;
  double F = a * F_[i] + b * F_[i + 1];
  if (interpolation_ == Interpolation::cubic)
    F += ((a * a * a - a) * M_[i] + (b * b * b - b) * M_[i + 1]) * h * h / 6.0;
  return F;
}

double Series::rate(double t) const {
  if (t < t_.front() || t > t_.back()) return 0.0;
  const std::size_t i = interval(t);
  const double h = t_[i + 1] - t_[i], a = (t_[i + 1] - t) / h, b = (t - t_[i]) / h;
  double dF = (F_[i + 1] - F_[i]) / h;
  if (interpolation_ == Interpolation::cubic)
    dF += (-(3 * a * a - 1) * M_[i] + (3 * b * b - 1) * M_[i + 1]) * h / 6.0;
  return dF;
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
      for (int k = 0; k <= 64; ++k) sampled = std::max(sampled, std::abs(value(t_[i] + delta * k)));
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

Series read_series_csv(const std::filesystem::path& file, Series::Interpolation interpolation) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot read the series file");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(file.string() + ": empty series file");
  std::vector<double> t, F;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::istringstream row(line);
    std::string a, b, extra;
    if (!std::getline(row, a, ',') || !std::getline(row, b, ',') || std::getline(row, extra, ','))
      throw std::runtime_error(file.string() + ":" + std::to_string(number) +
                               ": expected two columns t,F");
    try {
      std::size_t pa = 0, pb = 0;
      const double ta = std::stod(a, &pa), Fb = std::stod(b, &pb);
      if (a.find_first_not_of(" \t", pa) != std::string::npos ||
          b.find_first_not_of(" \t", pb) != std::string::npos)
        throw std::invalid_argument("trailing characters");
      t.push_back(ta);
      F.push_back(Fb);
    } catch (const std::exception&) {
      throw std::runtime_error(file.string() + ":" + std::to_string(number) +
                               ": not two numbers: '" + line + "'");
    }
  }
  try {
    return Series(std::move(t), std::move(F), interpolation);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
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

double Forcing::next_breakpoint(double t) const {
  double next = std::numeric_limits<double>::infinity();
  for (const AxisForcing* a : {&x, &y}) {
    const auto& b = a->breakpoints();
    auto it = std::upper_bound(b.begin(), b.end(), t);
    if (it != b.end()) next = std::min(next, *it);
  }
  return next;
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
