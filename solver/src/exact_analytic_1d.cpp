// solve_exact_analytic_1d: the exact model of a collinear scene, piecewise in closed form.
// Along the unit direction d of collinear_direction(scene) the motion is scalar,
//   z'' + xi z' + z + mu_k sgn(z') = G(t) = d . F(t)          (Eqs. 10-11 on the line),
// and each slide (constant sgn z' = s) is a linear ODE with the constant force -mu_k s: its
// solution is a particular part (the constant -mu_k s plus one closed-form term per harmonic,
// the secular (t - t0) sin form at exact resonance xi = 0, Omega = 1) plus the homogeneous part
// through the closed-form matrix exponential exp(A tau), A = [[0, 1], [-1, -xi]] (under-,
// critically and over-damped). No ODE integrator is used. Stops are the roots of z'(t), found by
// sampling s z' (and its local minima, roots of z'') and refined with TOMS 748; breakaways are the
// roots of |G(t) - z_s| = mu_s (find_upcrossing).
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <vector>

#include "coulomb2d/exact_model.hpp"

namespace coulomb2d {

namespace {

/// One harmonic term of G(t) and its particular solution of z'' + xi z' + z = beta cos(W t + p).
struct Term {
  double beta, Omega, phi;
  bool secular;           // xi = 0 and Omega = 1: p = beta/2 (t - t0) sin(t + phi)
  std::complex<double> H; // beta e^{i phi} / (1 - W^2 + i xi W) otherwise
};

/// The scalar problem on the line.
class Line {
public:
  Line(const Scene& scene, Vec2 d) : scene_(scene), d_(d), xi_(scene.system.xi_x) {
    const auto add = [&](const AxisForcing& axis, double w) {
      for (Harmonic h : axis.harmonics()) {
        if (h.beta == 0.0 || w == 0.0) continue;
        if (h.Omega < 0.0) {
          h.Omega = -h.Omega;
          h.phi = -h.phi;
        }
        Term term{h.beta * w, h.Omega, h.phi, false, {}};
        const std::complex<double> den(1.0 - h.Omega * h.Omega, xi_ * h.Omega);
        if (xi_ == 0.0 && std::abs(h.Omega - 1.0) <= 4.0 * std::numeric_limits<double>::epsilon())
          term.secular = true;
        else
          term.H = std::polar(term.beta, h.phi) / den;
        terms_.push_back(term);
      }
    };
    add(scene.forcing.x, d.x);
    add(scene.forcing.y, d.y);
    zeta_ = xi_ / 2.0;
    w_ = std::sqrt(std::abs(1.0 - zeta_ * zeta_));
  }

  double G(double t) const { return dot(d_, scene_.forcing.value(t)); }
  double dG(double t) const { return dot(d_, scene_.forcing.rate(t)); }
  double xi() const { return xi_; }

  /// The particular solution (value, rate) at t of the slide with friction term -mu_k s
  /// that started at t0.
  std::pair<double, double> particular(double t, double t0, double s) const {
    double p = -scene_.system.mu_k * s, dp = 0.0;
    for (const Term& k : terms_) {
      if (k.secular) {
        const double ph = k.Omega * t + k.phi;
        p += 0.5 * k.beta * (t - t0) * std::sin(ph);
        dp += 0.5 * k.beta * (std::sin(ph) + (t - t0) * std::cos(ph));
      } else {
        const std::complex<double> e = std::polar(1.0, k.Omega * t) * k.H;
        p += e.real();
        dp += -k.Omega * e.imag();
      }
    }
    return {p, dp};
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

private:
  const Scene& scene_;
  Vec2 d_;
  double xi_, zeta_, w_;
  std::vector<Term> terms_;
};

/// A slide: the closed-form solution from (t0, z0, z0') with sgn z' = s.
struct Slide {
  const Line* line;
  double t0, s, e0, e1;
  Slide(const Line& l, double t_start, double z0, double dz0, double sign)
      : line(&l), t0(t_start), s(sign) {
    const auto [p, dp] = l.particular(t_start, t_start, sign);
    e0 = z0 - p;
    e1 = dz0 - dp;
  }
  std::pair<double, double> at(double t) const {
    const auto [p, dp] = line->particular(t, t0, s);
    const auto [h, dh] = line->homogeneous(t - t0, e0, e1);
    return {p + h, dp + dh};
  }
};

double sgn(double a) {
  return a > 0.0 ? 1.0 : (a < 0.0 ? -1.0 : 0.0);
}

} // namespace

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
  const Line line(scene, d);
  const double mu_s = scene.system.mu_s, mu_k = scene.system.mu_k;
  const double t_end = run_duration(scene);
  const double h = exact::output_step(scene);
  sol.t_begin = std::max(0.0, options.record_from);

  const auto state_of = [&](double z, double dz) { return make_state(z * d, dz * d); };
  const auto slip_sample = [&](double t, double z, double dz, double s) {
    return exact::Recorder::slip_sample(scene, t, state_of(z, dz), s * d);
  };
  const auto stick_sample = [&](double t, double z) {
    return exact::Recorder::stick_sample(scene, t, z * d);
  };
  const auto progress = [&](double t) {
    if (options.progress && sol.stats.steps % 256 == 0) options.progress(std::min(1.0, t / t_end));
  };

  double t = 0.0, z = dot(d, position(scene.start)), dz = dot(d, velocity(scene.start));
  double s = sgn(dz);
  bool stuck = false;
  if (dz == 0.0) { // at rest: stick, or break away at once along F_in
    const double F_in = line.G(0.0) - z;
    if (exact::stop_is_reversal({F_in, 0.0}, {line.dG(0.0), 0.0}, mu_s)) {
      s = sgn(F_in);
      if (!rec.event(EventKind::breakaway, stick_sample(0.0, z), slip_sample(0.0, z, 0.0, s)))
        return sol;
    } else {
      stuck = true;
      rec.sample(stick_sample(0.0, z));
    }
  } else {
    rec.sample(slip_sample(0.0, z, dz, s));
  }

  while (t < t_end) {
    ++sol.stats.steps;
    progress(t);
    if (stuck) {
      const auto tb =
          exact::find_breakaway(scene.forcing, z * d, mu_s, t, t_end, h, sol.stats.rhs_calls);
      const double t_stop = tb.value_or(t_end);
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
      if (!rec.event(EventKind::breakaway, stick_sample(t, z), slip_sample(t, z, 0.0, s)))
        return sol;
      continue;
    }
    // A slide from (t, z, dz) with sgn z' = s: find the first root of z' by sampling s z' on the
    // output grid, with a check of the local minima of s z' (roots of z'') between samples.
    Slide slide(line, t, z, dz, s);
    const auto dz_at = [&](double tt) {
      ++sol.stats.rhs_calls;
      return slide.at(tt).second;
    };
    const auto acc_at = [&](double tt) {
      ++sol.stats.rhs_calls;
      const auto [zz, vv] = slide.at(tt);
      return line.G(tt) - line.xi() * vv - zz - mu_k * s;
    };
    double a = t, ua = s * dz, ca = s * acc_at(t);
    std::optional<double> t_root;
    for (int k = 1; a < t_end; ++k) {
      const double b = std::min(t + k * h, t_end);
      const double ub = s * dz_at(b), cb = s * acc_at(b);
      if (ub <= 0.0) { // (ua = 0 only at a start from rest, where s z'' >= 0: degenerate)
        t_root = ua > 0.0 ? exact::bracketed_root(dz_at, a, b, s * ua, s * ub) : a;
        break;
      }
      if (ua > 0.0 && ca < 0.0 && cb > 0.0) { // a local minimum of s z' in (a, b)
        const double tm = exact::bracketed_root(acc_at, a, b, s * ca, s * cb);
        const double um = s * dz_at(tm);
        if (um <= 0.0) {
          t_root = exact::bracketed_root(dz_at, a, tm, s * ua, s * um);
          break;
        }
      }
      if (b < t_end && rec.records(b)) {
        const auto [zb, vb] = slide.at(b);
        rec.sample(slip_sample(b, zb, vb, s));
      }
      a = b;
      ua = ub;
      ca = cb;
      if (b >= t_end) break;
    }
    if (!t_root) { // slides to the end
      const auto [ze, ve] = slide.at(t_end);
      rec.sample(slip_sample(t_end, ze, ve, s));
      t = t_end;
      z = ze;
      dz = ve;
      break;
    }
    t = *t_root;
    z = slide.at(t).first;
    dz = 0.0;
    if (!std::isfinite(z)) {
      rec.fail(Status::non_finite, "non-finite position at t = " + std::to_string(t));
      return sol;
    }
    const Sample before = slip_sample(t, z, 0.0, s);
    const double F_in = line.G(t) - z;
    if (exact::stop_is_reversal({F_in, 0.0}, {line.dG(t), 0.0}, mu_s)) {
      s = sgn(F_in);
      if (!rec.event(EventKind::reversal, before, slip_sample(t, z, 0.0, s))) return sol;
    } else {
      stuck = true;
      if (!rec.event(EventKind::stop, before, stick_sample(t, z))) return sol;
    }
  }
  sol.t_end = t;
  return sol;
}

} // namespace coulomb2d
