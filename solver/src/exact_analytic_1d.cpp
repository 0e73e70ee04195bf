// solve_exact_analytic_1d: the exact model of a collinear scene, piecewise in closed form.
// Along the unit direction d of collinear_direction(scene) the motion is scalar,
//   z'' + xi z' + z + mu_k sgn(z') = G(t) = d . F(t)          (Eqs. 10-11 on the line),
// and each slide (constant sgn z' = s) is a linear ODE with the constant force -mu_k s: its
// solution is a particular part (the constant -mu_k s plus one closed-form term per forcing
// frequency, the secular (t - t0) sin form at exact resonance xi = 0, Omega = 1) plus the
// homogeneous part through the closed-form matrix exponential exp(A tau), A = [[0, 1], [-1, -xi]]
// (under-, critically and over-damped). No ODE integrator is used.
//
// Stops are the roots of z'(t). s z' is scanned on the output grid t0 + k h, with a check of its
// local minima (roots of z'') between grid points, and refined by Newton's method on the closed
// forms of z' and z'' from the root of a quintic Hermite interpolant, ended by the Newton error
// bound (stop_time). The scan takes steps of 4 h (1/16 of the shortest period) wherever
// positive_between() proves that s z' has no root in the step; every other step is scanned on
// the output grid (see the comment there). On the grid the closed form is carried from point to
// point by its exact one-step propagators. Output samples (where kept or streamed) are the
// direct closed form at the grid points, their evaluations counted apart (Stats::output_calls):
// the scan does not depend on what is recorded. (Before, the recorded window was scanned on the
// output grid in the direct closed form.)
// Breakaways are the roots of |G(t) - z_s| = mu_s: in closed form when G is one harmonic
// (LineBreakaway), else by the sampled search find_breakaway.
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

#include "coulomb2d/exact_model.hpp"

namespace coulomb2d {

namespace {

using Complex = std::complex<double>;
constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr double two_pi = 2.0 * std::numbers::pi;

/// a b without the NaN-recovery path of std::complex's operator* (the operands are finite).
Complex mul(Complex a, Complex b) {
  return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}

Complex unit_phasor(double angle) {
  return {std::cos(angle), std::sin(angle)};
}

/// One frequency of G(t) = d . F(t): the harmonics of both axes with this Omega >= 0 combined into
/// one phasor, G_Omega(t) = Re(F e^{i Omega t}) = sum of w beta cos(Omega t + phi), w = d.x, d.y.
struct Phasor {
  double Omega;
  Complex F;
};

std::vector<Phasor> line_phasors(const Forcing& forcing, Vec2 d) {
  std::vector<Phasor> out;
  const auto add = [&](const AxisForcing& axis, double w) {
    for (Harmonic h : axis.harmonics()) {
      if (h.beta == 0.0 || w == 0.0) continue;
      if (h.Omega < 0.0) { // cos(-W t + p) = cos(W t - p)
        h.Omega = -h.Omega;
        h.phi = -h.phi;
      }
      const Complex F = h.beta * w * unit_phasor(h.phi);
      const auto it =
          std::find_if(out.begin(), out.end(), [&](const Phasor& p) { return p.Omega == h.Omega; });
      if (it == out.end())
        out.push_back({h.Omega, F});
      else
        it->F += F;
    }
  };
  add(forcing.x, d.x);
  add(forcing.y, d.y);
  return out;
}

/// z and its first three derivatives at one time of a slide, and G, G' there.
struct Jet {
  double z, dz, ddz, dddz, G, dG;
};

/// One frequency of G and its particular solution of z'' + xi z' + z = Re(F e^{i Omega t}).
struct Term {
  double Omega;
  Complex F;
  bool secular; // xi = 0 and Omega = 1: p = (t - t0)/2 Im(F e^{i t})
  Complex H;    // F / (1 - Omega^2 + i xi Omega) otherwise: p = Re(H e^{i Omega t})
};

/// The exact one-step propagator of the grid t0 + k n h: e^{i Omega n h} per term and the 2x2
/// matrix exp(A n h) of the homogeneous part.
struct Propagator {
  std::vector<Complex> R;
  double m00 = 1.0, m01 = 0.0, m10 = 0.0, m11 = 1.0;
};

/// The scalar problem on the line.
class Line {
public:
  Line(const Scene& scene, Vec2 d, double h, int coarse)
      : scene_(scene), d_(d), xi_(scene.system.xi_x), mu_k_(scene.system.mu_k) {
    for (const Phasor& p : line_phasors(scene.forcing, d)) {
      if (p.F == Complex{}) continue;
      Term term{p.Omega, p.F, false, {}};
      if (xi_ == 0.0 && std::abs(p.Omega - 1.0) <= 4.0 * eps)
        term.secular = true;
      else
        term.H = p.F / Complex(1.0 - p.Omega * p.Omega, xi_ * p.Omega);
      terms_.push_back(term);
      if (term.secular)
        secular_bound_ += 0.5 * std::abs(p.F);
      else
        bound3_ += std::abs(term.H) * p.Omega * p.Omega * p.Omega;
    }
    zeta_ = xi_ / 2.0;
    w_ = std::sqrt(std::abs(1.0 - zeta_ * zeta_));
    fine_ = propagator(h);
    coarse_ = propagator(coarse * h);
  }

  double G(double t) const { return dot(d_, scene_.forcing.value(t)); }
  double dG(double t) const { return dot(d_, scene_.forcing.rate(t)); }
  double xi() const { return xi_; }
  std::size_t size() const { return terms_.size(); }
  const Propagator& fine() const { return fine_; }
  const Propagator& coarse() const { return coarse_; }

  /// P_j = e^{i Omega_j t} for every term.
  void phasors(double t, Complex* P) const {
    for (std::size_t j = 0; j < terms_.size(); ++j) P[j] = unit_phasor(terms_[j].Omega * t);
  }

  /// The jet at t = t0 + tau of the slide with friction term -mu_k s that started at t0, from the
  /// phasors P_j = e^{i Omega_j t} and the homogeneous part (hz, hdz) at t: z = p + hz,
  /// z' = p' + hdz, z'' = G - xi z' - z - mu_k s (the equation of motion), z''' its derivative.
  Jet jet(const Complex* P, double tau, double hz, double hdz, double s) const {
    double p = -mu_k_ * s, dp = 0.0, G = 0.0, dG = 0.0;
    for (std::size_t j = 0; j < terms_.size(); ++j) {
      const Term& k = terms_[j];
      const Complex FP = mul(k.F, P[j]);
      G += FP.real();
      dG -= k.Omega * FP.imag();
      if (k.secular) {
        p += 0.5 * tau * FP.imag();
        dp += 0.5 * (FP.imag() + tau * FP.real());
      } else {
        const Complex HP = mul(k.H, P[j]);
        p += HP.real();
        dp -= k.Omega * HP.imag();
      }
    }
    Jet out;
    out.z = p + hz;
    out.dz = dp + hdz;
    out.ddz = G - xi_ * out.dz - out.z - mu_k_ * s;
    out.dddz = dG - xi_ * out.ddz - out.dz;
    out.G = G;
    out.dG = dG;
    return out;
  }

  /// exp(A tau) applied to (e, e'): the homogeneous solution of z'' + xi z' + z = 0.
  std::pair<double, double> homogeneous(double tau, double e0, double e1) const {
    double C, S, E; // E C = exp(-zeta tau) cos-like, E S = exp(-zeta tau) sin-like / w
    if (zeta_ < 1.0) {
      E = std::exp(-zeta_ * tau);
      C = std::cos(w_ * tau);
      const double x = w_ * tau;
      S = std::abs(x) < 1e-8 ? tau * (1.0 - x * x / 6.0) : std::sin(x) / w_;
    } else {
      const double x = w_ * tau;
      if (x < 0.5) { // including critical damping, w = 0
        E = std::exp(-zeta_ * tau);
        C = std::cosh(x);
        S = x < 1e-8 ? tau * (1.0 + x * x / 6.0) : std::sinh(x) / w_;
      } else { // exp(-zeta tau) cosh(w tau) without overflow
        E = 1.0;
        const double ep = std::exp((w_ - zeta_) * tau), em = std::exp(-(w_ + zeta_) * tau);
        C = 0.5 * (ep + em);
        S = 0.5 * (ep - em) / w_;
      }
    }
    const double z = E * ((C + zeta_ * S) * e0 + S * e1);
    const double dz = E * (-S * e0 + (C - zeta_ * S) * e1);
    return {z, dz};
  }

  /// A bound of |p'''| over a slide up to tau after its start: sum |H| Omega^3, and
  /// |F|/2 (3 + tau) for a secular term (p''' = |F|/2 (3 sin'' + tau sin''')).
  double particular_bound3(double tau) const { return bound3_ + secular_bound_ * (3.0 + tau); }

private:
  Propagator propagator(double step) const {
    Propagator out;
    for (const Term& k : terms_) out.R.push_back(unit_phasor(k.Omega * step));
    std::tie(out.m00, out.m10) = homogeneous(step, 1.0, 0.0);
    std::tie(out.m01, out.m11) = homogeneous(step, 0.0, 1.0);
    return out;
  }

  const Scene& scene_;
  Vec2 d_;
  double xi_, mu_k_, zeta_, w_;
  std::vector<Term> terms_;
  double bound3_ = 0.0, secular_bound_ = 0.0;
  Propagator fine_, coarse_;
};

/// A slide: the closed-form solution from (t0, z0, z0') with sgn z' = s.
struct Slide {
  const Line* line;
  double t0, s, e0, e1;
  double bound3 = std::numeric_limits<double>::infinity(); // of the homogeneous part's |h'''|
  /// P0: the phasors at t_start.
  Slide(const Line& l, double t_start, double z0, double dz0, double sign, const Complex* P0)
      : line(&l), t0(t_start), s(sign) {
    const Jet p = l.jet(P0, 0.0, 0.0, 0.0, sign); // the particular part at t0
    e0 = z0 - p.z;
    e1 = dz0 - p.dz;
    // For xi >= 0 every derivative pair (h^(n), h^(n+1)) of the homogeneous part loses energy,
    // d/dt (g^2 + g'^2) = -2 xi g'^2 (g = h^(n) solves the same equation): |h'''(tau)| is at most
    // |(h''(0), h'''(0))|.
    if (l.xi() >= 0.0) {
      const double h2 = -l.xi() * e1 - e0, h3 = -l.xi() * h2 - e1;
      bound3 = std::sqrt(h2 * h2 + h3 * h3);
    }
  }
  /// The jet at t in closed form (P: room for the phasors).
  Jet at(double t, Complex* P) const {
    line->phasors(t, P);
    const double tau = t - t0;
    const auto [hz, hdz] = line->homogeneous(tau, e0, e1);
    return line->jet(P, tau, hz, hdz, s);
  }
  /// A bound of |z'''| on [t0, t].
  double bound3_until(double t) const { return line->particular_bound3(t - t0) + bound3; }
};

/// The slide on its grid t0 + k h: the phasors and the homogeneous part at the current point,
/// carried to the next one by the exact propagators (a rotation per term, exp(A n h)), and set
/// from the direct closed form every `reanchor` steps so that their round-off stays at a few ulp.
class Grid {
public:
  static constexpr int reanchor = 32;
  Grid(const Slide& slide, std::vector<Complex>& P, std::vector<Complex>& Q, double h)
      : slide_(slide), P_(P), Q_(Q), h_(h), hz_(slide.e0), hdz_(slide.e1) {}
  int k() const { return k_; }
  /// The jet n steps ahead by the propagators (the direct closed form when due), not yet taken.
  Jet trial(int n, const Propagator& M) {
    const double t = slide_.t0 + (k_ + n) * h_;
    if (since_ + 1 >= reanchor) {
      const Jet j = slide_.at(t, Q_.data());
      std::tie(qz_, qdz_) = slide_.line->homogeneous(t - slide_.t0, slide_.e0, slide_.e1);
      qsince_ = 0;
      return j;
    }
    for (std::size_t j = 0; j < P_.size(); ++j) Q_[j] = mul(P_[j], M.R[j]);
    qz_ = M.m00 * hz_ + M.m01 * hdz_;
    qdz_ = M.m10 * hz_ + M.m11 * hdz_;
    qsince_ = since_ + 1;
    return slide_.line->jet(Q_.data(), t - slide_.t0, qz_, qdz_, slide_.s);
  }
  /// Takes the trial step of n.
  void commit(int n) {
    std::swap(P_, Q_);
    hz_ = qz_;
    hdz_ = qdz_;
    since_ = qsince_;
    k_ += n;
  }
  /// One step to t (the grid point, or the end of the run) in the direct closed form.
  Jet direct(double t) {
    const Jet j = slide_.at(t, P_.data());
    std::tie(hz_, hdz_) = slide_.line->homogeneous(t - slide_.t0, slide_.e0, slide_.e1);
    since_ = 0;
    ++k_;
    return j;
  }

private:
  const Slide& slide_;
  std::vector<Complex>& P_; // the phasors at the current point
  std::vector<Complex>& Q_; // those of the trial step
  double h_;
  int k_ = 0, since_ = 0, qsince_ = 0;
  double hz_, hdz_, qz_ = 0.0, qdz_ = 0.0;
};

/// True when u = s z' > 0 on all of (a, a + H] is proven from u and u' at both ends and a bound
/// |u''| <= K on the step (Taylor's theorem with the Lagrange remainder):
///   chord:   u >= min(u_a, u_b) - K H^2 / 8 (the linear interpolant less its error bound);
///   ends:    u(a + tau) >= u_a + u'_a tau - K tau^2 / 2 > 0 for tau < tau_a, and
///            u(b - sig) >= u_b - u'_b sig - K sig^2 / 2 > 0 for sig < tau_b: tau_a + tau_b > H.
/// K is raised by 1 % against the round-off of u and of the bound.
bool positive_between(double ua, double ca, double ub, double cb, double H, double K) {
  if (!(ub > 0.0) || !(ua >= 0.0) || !(K < std::numeric_limits<double>::infinity())) return false;
  if (!(K > 0.0)) return true; // u linear
  K *= 1.01;
  if (std::min(ua, ub) > K * H * H / 8.0) return true;
  const double tau_a = (ca + std::sqrt(ca * ca + 2.0 * K * ua)) / K;
  const double tau_b = (-cb + std::sqrt(cb * cb + 2.0 * K * ub)) / K;
  return tau_a + tau_b > H;
}

/// The root in [0, 1] of the quintic Hermite interpolant of u from u, u', u'' at 0 and 1 (u0 > 0 >=
/// u1): Newton's method from the secant root, which it falls back to if Newton leaves [0, 1].
double hermite_root(double u0, double d0, double s0, double u1, double d1, double s1) {
  const double secant = u0 / (u0 - u1);
  double x = secant;
  for (int i = 0; i < 6; ++i) {
    const double x2 = x * x, x3 = x2 * x, x4 = x3 * x, x5 = x4 * x;
    const double p =
        u0 * (1.0 - 10.0 * x3 + 15.0 * x4 - 6.0 * x5) + d0 * (x - 6.0 * x3 + 8.0 * x4 - 3.0 * x5) +
        s0 * 0.5 * (x2 - 3.0 * x3 + 3.0 * x4 - x5) + u1 * (10.0 * x3 - 15.0 * x4 + 6.0 * x5) +
        d1 * (-4.0 * x3 + 7.0 * x4 - 3.0 * x5) + s1 * 0.5 * (x3 - 2.0 * x4 + x5);
    const double dp =
        (u1 - u0) * 30.0 * (x2 - 2.0 * x3 + x4) + d0 * (1.0 - 18.0 * x2 + 32.0 * x3 - 15.0 * x4) +
        s0 * 0.5 * (2.0 * x - 9.0 * x2 + 12.0 * x3 - 5.0 * x4) +
        d1 * (-12.0 * x2 + 28.0 * x3 - 15.0 * x4) + s1 * 0.5 * (3.0 * x2 - 8.0 * x3 + 5.0 * x4);
    const double step = p / dp;
    x -= step;
    if (!(x >= 0.0 && x <= 1.0)) return secant;
    if (std::abs(step) < 1e-9) break; // (x is then within ~1e-18 of the root of the quintic)
  }
  return x;
}

/// A stop: its time and z, G, G' there.
struct Stop {
  double t, z, G, dG;
};

/// The stop time: the root of u = s z' in [lo, hi] from the jets there, u(lo) > 0 >= u(hi), to
/// 1e-14 + 4 ulp in time. From the root of the quintic Hermite interpolant of u (through u, u',
/// u'' at both ends), Newton's method with the closed-form u' = s z'', ended by the error bound
/// of a Newton step with |u''| <= K (Slide::bound3_until): where K (hi - lo) <= |u'(t)| / 2, the
/// root t* is within 4/3 |d| of t (d = -u/u') and within K d^2 / |u'(t)| of t + d (Taylor).
/// Otherwise Halley's method (u'' = s z''' in closed form), kept inside the bracket (bisection
/// when a step leaves it, and after 8 steps).
Stop stop_time(const Slide& slide, double lo, double hi, const Jet& jlo, const Jet& jhi, Complex* P,
               std::int64_t& calls) {
  const double s = slide.s, L = hi - lo;
  const double K = 1.01 * slide.bound3_until(hi); // (1 %: the round-off of the bound)
  // The root is returned inside [lo, hi]: the grid's propagated u(lo) > 0 and the direct closed
  // form's can differ in the last bits, putting the Newton root an ulp before lo, behind the
  // sample at lo; the recorder then drops the reversal's two samples (time order) and the dense
  // output interpolates across the switch (found by coulomb2d continue's energy balance, 2e-6).
  const double lo0 = lo, hi0 = hi;
  const auto inside = [&](double t) { return std::clamp(t, lo0, hi0); };
  const auto tol = [](double a, double b) {
    return 1e-14 + 4.0 * eps * std::max(std::abs(a), std::abs(b));
  };
  double t = lo + L * hermite_root(s * jlo.dz, s * jlo.ddz * L, s * jlo.dddz * L * L, s * jhi.dz,
                                   s * jhi.ddz * L, s * jhi.dddz * L * L);
  if (!(t > lo && t < hi)) t = 0.5 * (lo + hi);
  for (int it = 0; it < 200; ++it) {
    const Jet j = slide.at(t, P);
    ++calls;
    const double u = s * j.dz, du = s * j.ddz, d2u = s * j.dddz;
    if (u == 0.0) return {t, j.z, j.G, j.dG};
    (u > 0.0 ? lo : hi) = t;
    const double newton = -u / du;
    if (K * (hi - lo) <= 0.5 * std::abs(du) &&
        K * newton * newton <= 0.25 * tol(t, t) * std::abs(du))
      return {inside(t + newton), j.z + j.dz * newton, j.G + j.dG * newton, j.dG}; // z' newton ~ 0
    const double den = 2.0 * du * du - u * d2u;
    const double step = den != 0.0 ? -2.0 * u * du / den : 0.0; // Halley
    const double tn = t + step;
    if (it < 8 && std::abs(step) <= tol(t, t) && tn >= lo && tn <= hi)
      return {inside(tn), j.z + j.dz * step, j.G + j.dG * step, j.dG}; // converged: a step ~ 0 more
    if (hi - lo <= tol(lo, hi)) break;
    t = it < 8 && tn > lo && tn < hi ? tn : 0.5 * (lo + hi);
  }
  ++calls;
  const Jet j = slide.at(hi, P); // the side of hi: the root is reached
  return {hi, j.z, j.G, j.dG};
}

/// The stop of a slide from rest at a (s z'(a) = 0, s z'' >= 0 there: s z' > 0 just after a)
/// whose s z' is back at or below 0 at b, one output step later: s z' is sampled at a + (b - a)
/// j/16 for the first sample at or below 0, with the last positive one before it (halving towards
/// a when even the first is not positive), and the root is located between them. Before this, a
/// slide from rest that ended within its first output step was taken to end at a itself: a stop
/// of zero length, and the same reversal again (an undamped line with mu_s = mu_k chattered).
/// A zero-length slide is kept only when no positive sample is found within 2^-40 (b - a).
Stop short_slide_stop(const Slide& slide, double a, double b, const Jet& ja, const Jet& jb,
                      Complex* P, std::int64_t& calls) {
  const double s = slide.s;
  double lo = a, hi = b;
  Jet jlo = ja, jhi = jb;
  // s z' at t moves the end of the bracket on its side: lo where positive, hi where not
  const auto split = [&](double t, const Jet& j) {
    if (s * j.dz > 0.0) {
      lo = t;
      jlo = j;
      return true;
    }
    hi = t;
    jhi = j;
    return false;
  };
  for (int j = 1; j < 16; ++j) { // up to the first sample at or below 0 (s z'(b) <= 0 is given)
    const double tj = a + (b - a) * j / 16.0;
    ++calls;
    if (!split(tj, slide.at(tj, P))) break;
  }
  for (int k = 0; k < 40 && !(lo > a); ++k) { // the first sample was already at or below 0
    const double tm = a + 0.5 * (hi - a);
    ++calls;
    split(tm, slide.at(tm, P));
  }
  if (!(lo > a)) return Stop{a, ja.z, ja.G, ja.dG};
  return stop_time(slide, lo, hi, jlo, jhi, P, calls);
}

/// A bracket [lo, hi] (s z'(lo) > 0 > s z'(hi)) of a root of s z' in the first output step [a, b]
/// of a slide that starts from rest (a reversal: s z'(a) = 0, s z''(a) > 0) where s z'(b) > 0:
/// the dip below 0 and back inside the step that its ends do not show. Each piece is first
/// tried with positive_between() (s z', s z'' at its ends, |z'''| <= K); a piece it cannot prove
/// root-free is halved, left half first, within `budget` evaluations of the closed form. A sample
/// counts as below 0 only under -noise (the closed form's round-off). The case: a reversal whose
/// net force barely exceeds mu_k (Den Hartog's non-stop orbit near his boundary at light
/// damping, xi 0.05, Omega 0.48, mu/beta 0.27479: s z' reaches 1e-5, falls to -5.4e-7 within
/// 0.08 time units and the mass sticks, a stop the output grid of step 0.2 did not see). Not
/// searched: a start with s z''(a) = 0 (a breakaway with mu_s = mu_k, where positive_between
/// cannot prove the pieces next to a at any size) and dips inside later steps that neither their
/// ends nor a located minimum show.
std::optional<std::pair<double, double>> dip_between(const Slide& slide, double a, double b,
                                                     const Jet& ja, const Jet& jb, double K,
                                                     double noise, Complex* P, std::int64_t& calls,
                                                     int& budget, Jet& jlo, Jet& jhi) {
  const double s = slide.s;
  if (budget <= 0 ||
      positive_between(std::max(0.0, s * ja.dz), s * ja.ddz, s * jb.dz, s * jb.ddz, b - a, K))
    return std::nullopt;
  const double m = 0.5 * (a + b);
  ++calls;
  --budget;
  const Jet jm = slide.at(m, P);
  Jet l, h;
  if (auto left = dip_between(slide, a, m, ja, jm, K, noise, P, calls, budget, l, h)) {
    jlo = l;
    jhi = h;
    return left;
  }
  if (s * jm.dz < -noise) { // the root is in (a, m]: bisect for the last positive sample before
    double lo = a, hi = m;
    l = ja;
    h = jm;
    for (int k = 0; k < 60 && !(s * l.dz > 0.0); ++k) { // (s z'(a) = 0: a is the start)
      const double t = 0.5 * (lo + hi);
      ++calls;
      const Jet j = slide.at(t, P);
      if (s * j.dz > 0.0) {
        lo = t;
        l = j;
      } else {
        hi = t;
        h = j;
      }
    }
    if (!(s * l.dz > 0.0)) return std::nullopt;
    jlo = l;
    jhi = h;
    return std::pair{lo, hi};
  }
  if (auto right = dip_between(slide, m, b, jm, jb, K, noise, P, calls, budget, l, h)) {
    jlo = l;
    jhi = h;
    return right;
  }
  return std::nullopt;
}

double sgn(double a) {
  return a > 0.0 ? 1.0 : (a < 0.0 ? -1.0 : 0.0);
}

} // namespace

namespace exact {

LineBreakaway::LineBreakaway(const Forcing& forcing, Vec2 d) : forcing_(&forcing), d_(d) {
  if (!forcing.harmonic_only()) return;
  const std::vector<Phasor> ph = line_phasors(forcing, d);
  if (ph.size() != 1 || !(ph[0].Omega > 0.0) || ph[0].F == Complex{}) return;
  beta_ = std::abs(ph[0].F);
  Omega_ = ph[0].Omega;
  phi_ = std::arg(ph[0].F);
}

LineBreakaway::Result LineBreakaway::operator()(double z_s, double mu_s, double t0, double t1,
                                                double h, std::int64_t& calls,
                                                bool after_touch) const {
  // G(t) = beta cos(theta), theta = Omega t + phi. |G - z_s| rises through mu_s where
  //   G = z_s + mu_s with G' > 0 (sin theta < 0): theta = -acos((z_s + mu_s) / beta) mod 2 pi, or
  //   G = z_s - mu_s with G' < 0 (sin theta > 0): theta = +acos((z_s - mu_s) / beta) mod 2 pi.
  // A level with 1 - 1e-6 < |c| < 1 + 1e-6 (tangent or nearly: the sampled search's margin
  // decides there) and a crossing within 1e-9 of t0 or t1 (which side of it is round-off) go to
  // find_breakaway, and so does a search after a touch.
  if (harmonic() && mu_s > 0.0 && t1 > t0 && !after_touch) {
    const double T = two_pi / Omega_, guard = 1e-9 * std::max(1.0, std::abs(t1));
    const double theta0 = Omega_ * t0 + phi_;
    bool decided = true;
    double best = std::numeric_limits<double>::infinity();
    double level = 0.0;
    for (const double sign : {1.0, -1.0}) { // the level z_s + sign mu_s
      const double l = z_s + sign * mu_s, c = l / beta_;
      if (std::abs(c) >= 1.0 + 1e-6) continue; // never reached
      if (std::abs(c) > 1.0 - 1e-6) {
        decided = false;
        break;
      }
      const double theta = -sign * std::acos(c);
      const double t = (theta + two_pi * std::ceil((theta0 - theta) / two_pi) - phi_) / Omega_;
      if (t - t0 <= guard || t0 - (t - T) <= guard) {
        decided = false;
        break;
      }
      if (t < best) {
        best = t;
        level = l;
      }
    }
    if (decided && best < std::numeric_limits<double>::infinity()) {
      // One Newton step on G(t) - level: acos is accurate to ~eps / |sin theta| and the step
      // removes the rounding of t (its own error is ~ the square of the step).
      const double a = Omega_ * best + phi_;
      best -= (beta_ * std::cos(a) - level) / (-beta_ * Omega_ * std::sin(a));
      ++calls;
    }
    if (decided && std::abs(best - t1) > guard) {
      if (best > t1) return {std::nullopt, true};
      return {best, true};
    }
  }
  return {find_breakaway(*forcing_, z_s * d_, mu_s, t0, t1, h, calls, after_touch), false};
}

} // namespace exact

Solution solve_exact_analytic_1d(const Scene& scene, const SolveOptions& options) {
  Solution sol;
  sol.solver = "exact/analytic-1d";
  sol.exact_stick = true;
  exact::Recorder rec(sol, options);
  const auto dir = collinear_direction(scene);
  if (!dir) {
    rec.fail(Status::non_finite, "the scene is not collinear: the 1-D solver does not apply");
    return sol;
  }
  const Vec2 d = *dir;
  const double mu_s = scene.system.mu_s;
  const double t_end = run_duration(scene);
  const double h = exact::output_step(scene);
  // The coarse scan step before record_from: 4 output steps, 1/16 of the shortest period.
  constexpr int coarse = 4;
  const double H = coarse * h;
  const Line line(scene, d, h, coarse);
  const exact::LineBreakaway breakaway(scene.forcing, d);
  sol.t_begin = std::max(0.0, options.record_from);
  // Room for the output grid of the recorded window and the samples of a few events (up to 2^16
  // samples: beyond, the growth of the vector costs little, and a run that chatters ends early).
  if (t_end > sol.t_begin)
    sol.samples.reserve(static_cast<std::size_t>(std::min((t_end - sol.t_begin) / h, 65536.0)) +
                        16);

  const auto state_of = [&](double z, double dz) { return make_state(z * d, dz * d); };
  const auto slip_sample = [&](double t, double z, double dz, double s) {
    return exact::Recorder::slip_sample(scene, t, state_of(z, dz), s * d);
  };
  const auto stick_sample = [&](double t, double z) {
    return exact::Recorder::stick_sample(scene, t, z * d);
  };
  // Recorder::event stores the two samples only from record_from on: before, only the event.
  const auto event = [&](EventKind kind, double t, double z, const auto& before,
                         const auto& after) {
    return rec.records(t) ? rec.event(kind, before(), after()) : rec.mark(kind, t, z * d);
  };
  const auto progress = [&](double t) {
    if (options.progress && sol.stats.steps % 256 == 0) options.progress(std::min(1.0, t / t_end));
  };

  std::vector<Complex> P(line.size()), Q(line.size()), scratch(line.size());
  double t = 0.0, z = dot(d, position(scene.start)), dz = dot(d, velocity(scene.start));
  double s = sgn(dz);
  bool stuck = false;
  const auto done = [&]() -> Solution {
    sol.final_state = state_of(z, dz);
    return std::move(sol);
  };
  if (dz == 0.0) { // at rest: stick, or break away at once along F_in
    const double F_in = line.G(0.0) - z;
    if (exact::stop_is_reversal({F_in, 0.0}, {line.dG(0.0), 0.0}, mu_s)) {
      s = sgn(F_in);
      if (!rec.event(EventKind::breakaway, stick_sample(0.0, z), slip_sample(0.0, z, 0.0, s)))
        return done();
    } else {
      stuck = true;
      rec.sample(stick_sample(0.0, z));
    }
  } else {
    rec.sample(slip_sample(0.0, z, dz, s));
  }

  // A slide from rest that had zero length at a touch (|F_in| = mu_s to round-off): the mass did
  // not move, it sticks, and the next breakaway is searched after the touch.
  bool touch = false;
  while (t < t_end) {
    ++sol.stats.steps;
    progress(t);
    if (stuck) {
      const auto tb = breakaway(z, mu_s, t, t_end, h, sol.stats.rhs_calls, touch).t;
      touch = false;
      const double t_stop = tb.value_or(t_end);
      if (rec.records(t_stop)) // (else every tk < t_stop is before record_from)
        for (double tk = t + h; tk < t_stop; tk += h)
          if (rec.records(tk)) rec.sample(stick_sample(tk, z));
      rec.stick(t, t_stop, z * d);
      if (!tb) {
        rec.sample(stick_sample(t_end, z));
        t = t_end;
        break;
      }
      t = *tb;
      s = sgn(line.G(t) - z);
      stuck = false;
      dz = 0.0;
      if (!event(
              EventKind::breakaway, t, z, [&] { return stick_sample(t, z); },
              [&] { return slip_sample(t, z, 0.0, s); }))
        return done();
      continue;
    }
    // A slide from (t, z, dz) with sgn z' = s: find the first root of z' by scanning s z' on the
    // output grid t + k h, with a check of the local minima of s z' (roots of z'') between grid
    // points. Each step of 4 h before record_from is first tried whole: it is taken when
    // positive_between() proves s z' > 0 on it from s z', s z'' at its ends and the bound of
    // |z'''| (Slide::bound3_until); else its 4 output steps are scanned as before. A step proven
    // root-free holds no root the output-grid scan could find (that scan reports a root only
    // where s z' <= 0 at a grid point or at a located minimum), so the stops found are those of
    // the output-grid scan, with no assumption on how far apart the extrema of z' lie (z' on a
    // slide is a sum of sinusoids of the forcing frequencies and a damped oscillation at the
    // natural one, so its extrema can come close together). Inside the recorded window every
    // output step is evaluated in the direct closed form and sampled as before.
    line.phasors(t, P.data());
    ++sol.stats.rhs_calls;
    const Slide slide(line, t, z, dz, s, P.data());
    Grid grid(slide, P, Q, h);
    const Jet j0 = line.jet(P.data(), 0.0, slide.e0, slide.e1, s);
    const auto acc_at = [&](double tt) {
      ++sol.stats.rhs_calls;
      return slide.at(tt, scratch.data()).ddz;
    };
    double a = t, ua = s * dz, ca = s * j0.ddz;
    Jet ja = j0;
    std::optional<Stop> stop;
    bool slides_to_end = false;
    while (!stop && !slides_to_end) {
      const double bc = t + (grid.k() + coarse) * h;
      if (bc < t_end) { // the whole step of 4 h
        const Jet jb = grid.trial(coarse, line.coarse());
        ++sol.stats.rhs_calls;
        const double ub = s * jb.dz, cb = s * jb.ddz;
        if (positive_between(ua, ca, ub, cb, H, slide.bound3_until(bc))) {
          if (rec.records(bc))
            for (int i = 1; i <= coarse; ++i) { // the output grid in the step
              const double tk = t + (grid.k() + i) * h;
              if (!rec.records(tk)) continue;
              const Jet jk = slide.at(tk, scratch.data());
              ++sol.stats.output_calls;
              rec.sample(slip_sample(tk, jk.z, jk.dz, s));
            }
          grid.commit(coarse);
          a = bc;
          ua = ub;
          ca = cb;
          ja = jb;
          continue;
        }
      }
      for (int i = 0; i < coarse; ++i) { // output steps
        const double b = std::min(t + (grid.k() + 1) * h, t_end);
        const Jet jb = [&] {
          if (b < t_end) {
            const Jet j = grid.trial(1, line.fine());
            grid.commit(1);
            return j;
          }
          return grid.direct(b);
        }();
        ++sol.stats.rhs_calls;
        const double ub = s * jb.dz, cb = s * jb.ddz;
        if (ub <= 0.0 && ua > 0.0) {
          stop = stop_time(slide, a, b, ja, jb, scratch.data(), sol.stats.rhs_calls);
          break;
        }
        if (ub <= 0.0) { // a slide from rest (ua = 0) that ends within this output step
          stop = short_slide_stop(slide, a, b, ja, jb, scratch.data(), sol.stats.rhs_calls);
          break;
        }
        if (ua > 0.0 && ca < 0.0 && cb > 0.0) { // a local minimum of s z' in (a, b)
          const double tm = exact::bracketed_root(acc_at, a, b, s * ca, s * cb);
          const Jet jm = slide.at(tm, scratch.data());
          ++sol.stats.rhs_calls;
          const double um = s * jm.dz;
          if (um <= 0.0) {
            stop = stop_time(slide, a, tm, ja, jm, scratch.data(), sol.stats.rhs_calls);
            break;
          }
        }
        if (a == t && ua == 0.0 && ca > 0.0 && ub > 0.0) { // dip_between: the step after a start
          Jet jlo, jhi;
          int budget = 64;
          const double K = slide.bound3_until(b), L = b - a;
          // the closed form's round-off in s z': eps times its terms, which are of the order of
          // the forces (the forcing G, the spring's z) and of the step's own scale
          const double noise =
              1e3 * eps *
              (std::abs(ja.G) + std::abs(ja.z) + std::abs(ub) + std::abs(ca) * L + K * L * L);
          // s z' rises to at least ca^2 / (2 K) before it can turn down: a dip is only told
          // from round-off when that is well above the noise (a breakaway with mu_s = mu_k has
          // ca = 0 up to round-off, and its s z' of ~1e-20 just after the start is noise)
          if (ca * ca > 2e3 * K * noise)
            if (const auto br = dip_between(slide, a, b, ja, jb, K, noise, scratch.data(),
                                            sol.stats.rhs_calls, budget, jlo, jhi)) {
              stop = stop_time(slide, br->first, br->second, jlo, jhi, scratch.data(),
                               sol.stats.rhs_calls);
              break;
            }
        }
        if (b < t_end && rec.records(b)) { // (the direct closed form: output work)
          const Jet jk = slide.at(b, scratch.data());
          ++sol.stats.output_calls;
          rec.sample(slip_sample(b, jk.z, jk.dz, s));
        }
        a = b;
        ua = ub;
        ca = cb;
        ja = jb;
        if (b >= t_end) {
          slides_to_end = true;
          break;
        }
      }
    }
    if (!stop) { // slides to the end
      const Jet je = slide.at(t_end, scratch.data());
      rec.sample(slip_sample(t_end, je.z, je.dz, s));
      t = t_end;
      z = je.z;
      dz = je.dz;
      break;
    }
    // A slide from rest of zero length: short_slide_stop found no positive s z' within 2^-40 of
    // its first output step, so s z'' at the start, the net force |F_in| - mu_k, is at the
    // closed form's round-off. That is a touch: with mu_s = mu_k where max |F_in| exceeds mu_s by
    // ~1e-10 relative, the mass slides at speeds of ~1e-14 for ~1e-4 time units, below the
    // round-off of z' (the phase Omega t of t ~ 100 alone is off by ~100 eps). Judged as a
    // reversal (|F_in| >= mu_s, increasing), the same zero-length slide came again in zero time
    // until the chatter guard ended the run (map_elliptic --full, dphi = 0, mu/beta = sqrt 2 (1 -
    // 2.6e-10)). It is a stop: the mass sticks, and the breakaway search starts after the touch
    // (once |F_in| has fallen below mu_s), which leaves out a displacement of ~1e-18.
    // (stop->z is the closed form's z at the start: equal to z up to its round-off)
    const bool zero_length = dz == 0.0 && stop->t == t;
    t = stop->t;
    z = stop->z;
    dz = 0.0;
    if (!std::isfinite(z)) {
      rec.fail(Status::non_finite, "non-finite position at t = " + std::to_string(t));
      return done();
    }
    const double F_in = stop->G - z; // G and G' in the closed form of the slide
    touch = zero_length;
    if (!touch && exact::stop_is_reversal({F_in, 0.0}, {stop->dG, 0.0}, mu_s)) {
      const double s_before = s;
      s = sgn(F_in);
      if (!event(
              EventKind::reversal, t, z, [&] { return slip_sample(t, z, 0.0, s_before); },
              [&] { return slip_sample(t, z, 0.0, s); }))
        return done();
    } else {
      stuck = true;
      if (!event(
              EventKind::stop, t, z, [&] { return slip_sample(t, z, 0.0, s); },
              [&] { return stick_sample(t, z); }))
        return done();
    }
  }
  sol.t_end = t;
  return done();
}

} // namespace coulomb2d
