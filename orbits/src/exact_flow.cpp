// The exact isotropic Coulomb law in 2-D with its variational equations (period_map.hpp).
//
// A slide obeys x'' = F_in - mu_k e, e = v/|v|, F_in = F(t) - q - Xi v (Eqs. 10-11, 23). Its
// Jacobian carries the friction term -mu_k (I - e e^T)/|v|, singular at both ends of a slide:
//  - the start from rest (breakaway at |F_in| = mu_s): |v| grows like (mu_s - mu_k) tau, or like
//    F_in.F' tau^2/(2 mu_k) when mu_s = mu_k. The transverse velocity variation obeys
//    dv_perp/dt = -mu_k v_perp/|v| + ..., a regular (mu_s > mu_k) or irregular (mu_s = mu_k)
//    singular point at tau = 0 whose one bounded solution starts from v_perp = 0. Radau IIA has
//    no stage at the step start, so a step from rest never evaluates the singular Jacobian: the
//    collocation solution of the variational equation is the bounded one (checked against finite
//    differences in tests/orbits/exact_flow_test.cpp).
//  - the turning stop (|F_in| < mu_k): |v| -> 0 linearly at the rate r = mu_k - F_in.e while e
//    turns towards F_in like (t* - t)^(|F_in|/r): not smooth in t. In the variable sigma with
//    dt/dsigma = |v| and the polar velocity v = e^l (cos th, sin th),
//      dt/dsigma = e^l, dq/dsigma = e^(2l) e, dl/dsigma = F_in.e - mu_k, dth/dsigma = F_in.e_perp,
//    the same approach is smooth: l falls linearly at the rate r, th relaxes exponentially (rate
//    |F_in|) to the direction of F_in, and t, q converge exponentially to (t*, q*). The
//    variations converge with them; the last piece below |v| = rho_stop is the first-order
//    extrapolation t* = t + |v|/r, q* = q + |v|^2/(2 r) e, differentiated.
// Mid-slide, where the friction term is not stiff (h mu_k <= 0.5 |v|, the event solver's rule),
// the state and its variation take explicit Runge-Kutta-Fehlberg 7(8) steps (odeint) at the
// asked rtol; Radau IIA takes the steps near rest and the approach in sigma.
// Events and their saltation matrices S = I + (f+ - f-) grad h^T / (dh/dt):
//  - stop: the stuck state (q*, 0) collapses every nearby state onto the nearby stop position:
//    the variation becomes (dq*, 0) (two zero columns: two multipliers exactly 0 on an orbit);
//  - breakaway at t_b, h = |F(t) - q_s|^2 - mu_s^2: dt_b = F_in.dq/(F_in.F'), dv+ = -a_b dt_b with
//    a_b = F_in - mu_k F_in/|F_in| the acceleration just after (zero when mu_s = mu_k).
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <boost/numeric/odeint/stepper/runge_kutta_fehlberg78.hpp>
#include <cmath>
#include <limits>
#include <numbers>

#include "coulomb2d/exact_model.hpp"
#include "flows.hpp"
#include "radau_iia.hpp"

namespace coulomb2d::orbits::detail {

namespace {

using Vec4 = Eigen::Matrix<double, 4, 1>;
using M4 = Eigen::Matrix<double, 4, 4>;
using Vec5 = Eigen::Matrix<double, 5, 1>;
using M5 = Eigen::Matrix<double, 5, 5>;
using Sens4 = Eigen::Matrix<double, 4, 4>; // d x / d s0 at fixed t
using Sens5 = Eigen::Matrix<double, 5, 4>; // d w / d s0 at fixed sigma

Vec2 xi_times(const System& sy, Vec2 a) {
  return {sy.xi_x * a.x, sy.xi_y * a.y};
}

/// The slide in t with the Cartesian velocity.
struct SlideT {
  const Scene* scene;
  Vec2 e0;                 // the friction direction at v = 0 (F_in/|F_in| at the breakaway)
  mutable double h = 1e-3; // the step being attempted (regularises |v| at rest)
  double rtol, atol;

  Vec2 direction(Vec2 v) const {
    const double sp = norm(v);
    return sp > 0.0 ? v / sp : e0;
  }
  void f(double t, const Vec4& y, Vec4& dy) const {
    const System& sy = scene->system;
    const Vec2 q{y[0], y[1]}, v{y[2], y[3]};
    const Vec2 F_in = input_force(sy, scene->forcing.value(t), q, v);
    const Vec2 a = F_in - sy.mu_k * direction(v);
    dy << v.x, v.y, a.x, a.y;
  }
  // J with |v| replaced at rest by the speed the step reaches halfway (|v'| h/2, or at a
  // breakaway with mu_s = mu_k, |F_in.F'|/mu_k h^2/8): Newton's matrix only.
  void jacobian(double t, const Vec4& y, double hh, const Vec4* f0, M4& J) const {
    const System& sy = scene->system;
    const Vec2 v{y[2], y[3]};
    double sp = norm(v);
    const Vec2 e = direction(v);
    if (sp == 0.0) {
      const double a0 = f0 ? std::hypot((*f0)[2], (*f0)[3]) : 0.0;
      const double jerk = std::abs(dot(e, scene->forcing.rate(t)));
      sp = std::max({0.5 * hh * a0, 0.125 * hh * hh * jerk, 1e-300});
    }
    const double k = sy.mu_k / sp;
    J.setZero();
    J(0, 2) = J(1, 3) = 1.0;
    J(2, 0) = J(3, 1) = -1.0;
    J(2, 2) = -sy.xi_x - k * (1.0 - e.x * e.x);
    J(2, 3) = J(3, 2) = k * e.x * e.y;
    J(3, 3) = -sy.xi_y - k * (1.0 - e.y * e.y);
  }
  void jac(double t, const Vec4& y, double hh, const Vec4& f0, M4& J) const {
    h = hh;
    jacobian(t, y, hh, &f0, J);
  }
  void jac_exact(double t, const Vec4& y, M4& J) const { jacobian(t, y, h, nullptr, J); }
  // The velocity's error relative to the speed (with a floor of 1e-6 atol): near rest the
  // direction of v decides the friction's, and with the plain atol + rtol |v_i| the first steps
  // of a slide from rest left it free while |v| < atol (the variations' error was ~ sqrt(rtol):
  // 1e-6 at rtol 1e-10 on Fig. 7-left's breakaway, against 1e-11 with this weight).
  Vec4 weights(const Vec4& y0, const Vec4& y1) const {
    Vec4 w;
    for (int i = 0; i < 2; ++i)
      w[i] = 1.0 / (atol + rtol * std::max(std::abs(y0[i]), std::abs(y1[i])));
    const double sp = std::max(std::hypot(y0[2], y0[3]), std::hypot(y1[2], y1[3]));
    w[2] = w[3] = 1.0 / (1e-6 * atol + rtol * sp);
    return w;
  }
};

/// The slide with its variation Y (x' = f, Y' = J Y) by odeint's explicit Runge-Kutta-Fehlberg
/// 7(8), for the steps where the friction Jacobian is not stiff (h mu_k <= 0.5 |v|, the scene's
/// event solver's rule): the state and the 16 entries of Y in one vector. The same scheme
/// applied to the variational equations is the exact derivative of the discrete step (at the
/// step sizes taken), as Radau's D is of its own.
using Aug = std::array<double, 20>;

struct AugSlide {
  const SlideT* sys;
  bool jac;
  void operator()(const Aug& u, Aug& du, double t) const {
    Vec4 y, dy;
    for (int i = 0; i < 4; ++i) y[i] = u[i];
    sys->f(t, y, dy);
    for (int i = 0; i < 4; ++i) du[i] = dy[i];
    if (!jac) {
      std::fill(du.begin() + 4, du.end(), 0.0);
      return;
    }
    M4 J;
    sys->jac_exact(t, y, J);
    const Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>> Y(u.data() + 4);
    Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>> dY(du.data() + 4);
    dY.noalias() = J * Y;
  }
};

/// The slide in sigma (dt/dsigma = |v|) with the polar velocity: w = (t, qx, qy, l, th).
struct SlideSigma {
  const Scene* scene;
  double rtol, atol;

  struct Local {
    double rho;
    Vec2 e, ep, F_in, dF;
  };
  Local local(const Vec5& w) const {
    const System& sy = scene->system;
    Local L;
    L.rho = std::exp(w[3]);
    L.e = {std::cos(w[4]), std::sin(w[4])};
    L.ep = {-L.e.y, L.e.x};
    L.F_in = scene->forcing.value(w[0]) - Vec2{w[1], w[2]} - L.rho * xi_times(sy, L.e);
    L.dF = scene->forcing.rate(w[0]);
    return L;
  }
  void f(double, const Vec5& w, Vec5& dw) const {
    const Local L = local(w);
    const double r2 = L.rho * L.rho;
    dw << L.rho, r2 * L.e.x, r2 * L.e.y, dot(L.F_in, L.e) - scene->system.mu_k, dot(L.F_in, L.ep);
  }
  // Columns t, qx, qy, l, th. dF_in/dt = F', /dq = -I, /dl = -rho Xi e, /dth = -rho Xi e_perp.
  void jacobian(const Vec5& w, M5& J) const {
    const System& sy = scene->system;
    const Local L = local(w);
    const double rho = L.rho, r2 = rho * rho;
    const Vec2 Xe = xi_times(sy, L.e), Xp = xi_times(sy, L.ep);
    J.setZero();
    J(0, 3) = rho;
    J(1, 3) = 2.0 * r2 * L.e.x;
    J(2, 3) = 2.0 * r2 * L.e.y;
    J(1, 4) = r2 * L.ep.x;
    J(2, 4) = r2 * L.ep.y;
    // l' = F_in.e - mu_k
    J(3, 0) = dot(L.dF, L.e);
    J(3, 1) = -L.e.x;
    J(3, 2) = -L.e.y;
    J(3, 3) = -rho * dot(Xe, L.e);
    J(3, 4) = dot(L.F_in, L.ep) - rho * dot(Xp, L.e);
    // th' = F_in.e_perp
    J(4, 0) = dot(L.dF, L.ep);
    J(4, 1) = -L.ep.x;
    J(4, 2) = -L.ep.y;
    J(4, 3) = -rho * dot(Xe, L.ep);
    J(4, 4) = -dot(L.F_in, L.e) - rho * dot(Xp, L.ep);
  }
  void jac(double, const Vec5& w, double, const Vec5&, M5& J) const { jacobian(w, J); }
  void jac_exact(double, const Vec5& w, M5& J) const { jacobian(w, J); }
  // An error dl or dth is a velocity error |v| dl: weighted as atol + rtol |v| of the velocity.
  Vec5 weights(const Vec5& y0, const Vec5& y1) const {
    Vec5 w;
    for (int i = 0; i < 3; ++i)
      w[i] = 1.0 / (atol + rtol * std::max(std::abs(y0[i]), std::abs(y1[i])));
    const double rho = std::exp(std::min(y0[3], y1[3]));
    w[3] = w[4] = 1.0 / (rtol + atol / rho);
    return w;
  }
};

enum class SlideEnd { end, stop, reversal, failed };

class ExactFlow {
public:
  ExactFlow(const Scene& scene, const FlowTolerances& tol)
      : scene_(scene), sy_(scene.system), jac_(tol.jacobian),
        // the tolerance transformation of the solver's Radau5 (radau5.hpp): a global error ~ rtol
        rtol_(0.2 * std::pow(tol.rtol, 0.8)), atol_(rtol_ * tol.atol / tol.rtol),
        rho_stop_factor_(std::min(1e-13, 0.01 * tol.rtol)), h_out_(exact::output_step(scene)),
        rtol_in_(tol.rtol), atol_in_(tol.atol) {}

  PeriodMapResult run(double t0, const State& s, double duration) {
    res_.solver = "orbits/exact-2d";
    t_ = t0;
    t_end_ = t0 + duration;
    x_ << s[0], s[1], s[2], s[3];
    Y_.setIdentity();
    bool stuck = false;
    Vec2 e0{};
    if (norm(velocity(s)) == 0.0) {
      const Vec2 F_in = scene_.forcing.value(t_) - position(s);
      non_differentiable("the start state is at rest (the map is not smooth at a stuck state)");
      if (exact::stop_is_reversal(F_in, scene_.forcing.rate(t_), sy_.mu_s)) {
        e0 = exact::unit_or_zero(F_in);
      } else {
        stuck = true;
        Y_.block<2, 4>(2, 0).setZero();
      }
    }
    while (t_ < t_end_) {
      if (stuck) {
        if (!stick()) break; // stuck until t_end
        e0 = exact::unit_or_zero(scene_.forcing.value(t_) - Vec2{x_[0], x_[1]});
        stuck = false;
      }
      const SlideEnd end = slide(e0);
      if (end == SlideEnd::failed) return finish(false);
      if (end == SlideEnd::end) break;
      if (end == SlideEnd::reversal) { // slides back from rest along F_in, without a stick
        e0 = exact::unit_or_zero(scene_.forcing.value(t_) - Vec2{x_[0], x_[1]});
        continue;
      }
      stuck = true;
    }
    return finish(true);
  }

private:
  void non_differentiable(const std::string& why) {
    if (res_.differentiable) res_.reason = why;
    res_.differentiable = false;
  }
  SlideEnd failed(const std::string& why) {
    res_.message = why;
    return SlideEnd::failed;
  }

  PeriodMapResult finish(bool ok) {
    res_.ok = ok && res_.message.empty();
    for (int i = 0; i < 4; ++i) res_.state[i] = x_[i];
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) res_.jacobian[i][j] = Y_(i, j);
    res_.stats.rhs_calls = counters_.rhs_calls + search_calls_;
    res_.stats.steps = counters_.steps;
    res_.stats.rejected = counters_.rejected;
    if (res_.differentiable && res_.reason.empty())
      res_.reason = "every stop is a turning stop and every breakaway transversal";
    return std::move(res_);
  }

  // Stuck at q = x_(0..1) from t_: the breakaway, with its saltation; false when it stays stuck
  // until t_end.
  bool stick() {
    const Vec2 q{x_[0], x_[1]};
    const auto tb =
        exact::find_breakaway(scene_.forcing, q, sy_.mu_s, t_, t_end_, h_out_, search_calls_);
    const double t1 = tb.value_or(t_end_);
    res_.stick_intervals.push_back({t_, t1, q});
    if (t1 > t_) res_.full_stop = true;
    if (!tb) {
      t_ = t_end_;
      return false;
    }
    const Vec2 F_in = scene_.forcing.value(*tb) - q;
    const Vec2 dF = scene_.forcing.rate(*tb);
    const double g = dot(F_in, dF); // (d/dt |F_in|^2)/2 > 0 at an upward crossing
    res_.events.push_back({EventKind::breakaway, *tb, q, g});
    if (!(g > 1e-12 * norm(F_in) * norm(dF)))
      non_differentiable("a breakaway where |F_in| touches mu_s tangentially");
    // dt_b = F_in.dq/g, dv+ = -a_b dt_b
    const Vec2 a_b = F_in - sy_.mu_k * exact::unit_or_zero(F_in);
    Eigen::Matrix<double, 1, 4> dtb = (F_in.x * Y_.row(0) + F_in.y * Y_.row(1)) / g;
    Y_.row(2) = -a_b.x * dtb;
    Y_.row(3) = -a_b.y * dtb;
    t_ = *tb;
    x_[2] = x_[3] = 0.0;
    return true;
  }

  SlideEnd slide(Vec2 e0) {
    SlideT sys{&scene_, e0, 1e-3, rtol_, atol_};
    RadauIIA<4, SlideT> radau(sys, rtol_, counters_);
    v_peak_ = std::hypot(x_[2], x_[3]);
    double h = h_t_ > 0.0 ? h_t_ : h_out_ / 16.0;
    if (v_peak_ == 0.0) h = std::min(h, h_out_ / 16.0);
    while (t_ < t_end_) {
      if (counters_.steps + counters_.rejected > step_budget)
        return failed("step budget exceeded at t = " + std::to_string(t_));
      const Vec2 v0{x_[2], x_[3]};
      const double sp0 = norm(v0);
      v_peak_ = std::max(v_peak_, sp0);
      // the approach guard: a turning stop predicted within two steps -> sigma
      if (sp0 > 0.0) {
        const Vec2 e = v0 / sp0;
        const Vec2 F_in = input_force(sy_, scene_.forcing.value(t_), {x_[0], x_[1]}, v0);
        const double r = sy_.mu_k - dot(F_in, e);
        if (r > 0.0 && sp0 < approach * r * h) {
          const SlideEnd end = approach_sigma();
          if (end != SlideEnd::end || t_ >= t_end_) return end;
          radau.reset(); // the speed grows again: back to steps in t
          continue;
        }
      }
      bool to_end = false;
      double hs = h;
      if (t_ + hs >= t_end_) {
        hs = t_end_ - t_;
        to_end = true;
      }
      Vec4 x1;
      M4 D;
      // not stiff: rkf78 (explicit_step); else Radau IIA
      const bool expl = sp0 > 0.0 && hs * sy_.mu_k <= explicit_limit * sp0;
      bool accepted = false;
      double h_next = h;
      if (expl) {
        const auto e = explicit_step(sys, hs, x1, D);
        accepted = e.accepted;
        h_next = e.h_next;
      } else {
        const auto r = radau.try_step(t_, x_, hs, x1, jac_ ? &D : nullptr);
        accepted = r.accepted;
        h_next = r.h_next;
      }
      if (!accepted) {
        h = h_next;
        if (!(h > 1e-14 * std::max(1.0, std::abs(t_))))
          return failed("step size underflow at t = " + std::to_string(t_));
        continue;
      }
      const Vec2 v1{x1[2], x1[3]};
      if (sp0 > 0.0 && dot(v1, v0) <= 0.0) { // the step crossed a stop: approach in sigma
        radau.reset();
        const SlideEnd end = approach_sigma();
        if (end != SlideEnd::end || t_ >= t_end_) return end;
        continue;
      }
      x_ = x1;
      if (jac_) Y_ = D * Y_;
      t_ = to_end ? t_end_ : t_ + hs;
      h = h_next;
      h_t_ = std::min(h, 8.0 * h_out_);
      if (expl) radau.reset(); // (its predicted stages belong to its own last step)
    }
    return SlideEnd::end;
  }

  // The slide from the sliding state (t_, x_) in sigma: to the stop, to t_end, or until the speed
  // has doubled since the entry (then back in t: SlideEnd::end with t_ < t_end_).
  SlideEnd approach_sigma() {
    SlideSigma sys{&scene_, rtol_, atol_};
    RadauIIA<5, SlideSigma> radau(sys, rtol_, counters_);
    ++res_.stats.approaches;
    const Vec2 v{x_[2], x_[3]};
    const double sp = norm(v);
    const double rho_entry = sp;
    Vec5 w;
    w << t_, x_[0], x_[1], std::log(sp), std::atan2(v.y, v.x);
    const Vec2 e = v / sp, ep{-e.y, e.x};
    Sens5 Z;
    if (jac_) {
      Z.row(0).setZero(); // fixed t
      Z.row(1) = Y_.row(0);
      Z.row(2) = Y_.row(1);
      Z.row(3) = (e.x * Y_.row(2) + e.y * Y_.row(3)) / sp;
      Z.row(4) = (ep.x * Y_.row(2) + ep.y * Y_.row(3)) / sp;
    }
    const Vec2 F_in = input_force(sy_, scene_.forcing.value(t_), {x_[0], x_[1]}, v);
    const double r0 = std::abs(sy_.mu_k - dot(F_in, e));
    double h = 0.5 / std::max(r0, 1e-3 * sy_.mu_k + 1e-300);
    h = std::min(h, std::max(h_t_, h_out_ / 64.0) / sp);
    const double rho_stop = rho_stop_factor_ * std::max(v_peak_, 1e-300);
    while (true) {
      if (counters_.steps + counters_.rejected > step_budget)
        return failed("step budget exceeded at t = " + std::to_string(w[0]));
      Vec5 w1;
      M5 D;
      auto r = radau.try_step(0.0, w, h, w1, jac_ ? &D : nullptr);
      if (!r.accepted) {
        h = r.h_next;
        if (!(h * std::exp(w[3]) > 1e-14 * std::max(1.0, std::abs(w[0])) || h > 1e-300))
          return failed("sigma step underflow at t = " + std::to_string(w[0]));
        continue;
      }
      if (w1[0] > t_end_) { // land on t_end: the sigma step whose t is t_end (secant iteration)
        double ha = 0.0, ta = w[0], hb = h, tb = w1[0];
        for (int it = 0; it < 30; ++it) {
          const double hc = ha + (t_end_ - ta) * (hb - ha) / (tb - ta);
          radau.reset();
          const auto rc = radau.try_step(0.0, w, hc, w1, jac_ ? &D : nullptr, true);
          if (!rc.accepted) return failed("landing step failed");
          const double tc = w1[0];
          if (std::abs(tc - t_end_) <= 4.0 * eps * std::max(1.0, std::abs(t_end_))) break;
          if (tc > t_end_) {
            hb = hc;
            tb = tc;
          } else {
            ha = hc;
            ta = tc;
          }
        }
        w = w1;
        if (jac_) Z = D * Z;
        to_t(w, Z);
        // the last round-off of t: x(t_end) = x(t) + f_t (t_end - t)
        Vec4 ft;
        SlideT st{&scene_, {}, 1e-3, rtol_, atol_};
        st.f(w[0], x_, ft);
        x_ += ft * (t_end_ - w[0]);
        t_ = t_end_;
        res_.stats.ended_in_sigma = true;
        return SlideEnd::end;
      }
      w = w1;
      if (jac_) Z = D * Z;
      h = r.h_next;
      const auto L = sys.local(w);
      v_peak_ = std::max(v_peak_, L.rho);
      const double rate = sy_.mu_k - dot(L.F_in, L.e); // -dl/dsigma
      if (L.rho <= rho_stop && rate > 0.0) return stop(sys, w, Z);
      if (rate < 0.0 && L.rho > 2.0 * rho_entry) { // the speed grows again: back to t
        to_t(w, Z);
        t_ = w[0];
        return SlideEnd::end;
      }
      if (w[3] < std::log(1e-290))
        return failed("the speed fell below 1e-290 without a stop at t = " + std::to_string(w[0]));
    }
  }

  // From sigma to t: x = (q, e^l e(th)), d x / d s0 at fixed t = X_w Z - f_t Z_t.
  void to_t(const Vec5& w, const Sens5& Z) {
    const double rho = std::exp(w[3]);
    const Vec2 e{std::cos(w[4]), std::sin(w[4])}, ep{-e.y, e.x};
    x_ << w[1], w[2], rho * e.x, rho * e.y;
    t_ = w[0];
    if (!jac_) return;
    Vec4 ft;
    SlideT st{&scene_, {}, 1e-3, rtol_, atol_};
    st.f(w[0], x_, ft);
    Sens4 Y;
    Y.row(0) = Z.row(1);
    Y.row(1) = Z.row(2);
    Y.row(2) = rho * (e.x * Z.row(3) + ep.x * Z.row(4));
    Y.row(3) = rho * (e.y * Z.row(3) + ep.y * Z.row(4));
    for (int i = 0; i < 4; ++i) Y.row(i) -= ft[i] * Z.row(0);
    Y_ = Y;
  }

  // The stop extrapolated from w (|v| = rho <= rho_stop, decelerating):
  // t* = t + rho/r, q* = q + rho^2/(2 r) e, r = mu_k - F_in.e, with their derivatives; then the
  // collapse onto the stuck state (q*, 0). Moving along F_in (F_in.e > 0) it is a turning stop.
  // Moving against F_in (a nearly collinear approach, F_in.e < 0) the exact law turns the
  // direction towards F_in at a speed that shrinks without bound as the approach becomes
  // collinear (the angle to -F_in grows like |v|^(-|F_in|/r)); whether and where that turn is
  // resolved is a matter of round-off (Radau's L-stability damps the growing angle for long
  // sigma steps), so it is decided here, at rho_stop: with |F_in| > mu_k the mass slides back
  // along F_in at once (a reversal without stick, also when |F_in| <= mu_s: only an exactly
  // collinear motion sticks there), otherwise it stops. Not differentiable.
  SlideEnd stop(const SlideSigma& sys, const Vec5& w, const Sens5& Z) {
    const auto L = sys.local(w);
    const double rho = L.rho, r = sy_.mu_k - dot(L.F_in, L.e);
    const double ts = w[0] + rho / r;
    const Vec2 qs = Vec2{w[1], w[2]} + (rho * rho / (2.0 * r)) * L.e;
    if (jac_) {
      M5 J;
      sys.jacobian(w, J);
      Eigen::Matrix<double, 1, 5> drho = Eigen::Matrix<double, 1, 5>::Zero();
      drho(3) = rho;
      const Eigen::Matrix<double, 1, 5> dr = -J.row(3);
      Eigen::Matrix<double, 1, 5> dts = drho / r - rho * dr / (r * r);
      dts(0) += 1.0;
      const Eigen::Matrix<double, 1, 5> ds = rho * drho / r - rho * rho * dr / (2.0 * r * r);
      Eigen::Matrix<double, 1, 5> dqx = L.e.x * ds, dqy = L.e.y * ds;
      dqx(1) += 1.0;
      dqy(2) += 1.0;
      dqx(4) += rho * rho / (2.0 * r) * L.ep.x;
      dqy(4) += rho * rho / (2.0 * r) * L.ep.y;
      Y_.row(0) = dqx * Z;
      Y_.row(1) = dqy * Z;
      Y_.row(2).setZero();
      Y_.row(3).setZero();
      (void)dts; // the stop time does not enter the stuck state (the breakaway depends on q* only)
    }
    const Vec2 F_at = scene_.forcing.value(ts) - qs;
    x_ << qs.x, qs.y, 0.0, 0.0;
    if (dot(L.F_in, L.e) < 0.0) { // a nearly collinear approach against F_in
      non_differentiable("a nearly collinear approach to rest against F_in at t = " +
                         std::to_string(ts) + " (the turn towards F_in is not resolved)");
      const bool back = norm(F_at) > sy_.mu_k;
      res_.events.push_back({back ? EventKind::reversal : EventKind::stop, ts, qs, norm(F_at)});
      t_ = std::min(ts, t_end_);
      if (t_ >= t_end_) return SlideEnd::end;
      return back ? SlideEnd::reversal : SlideEnd::stop;
    }
    if (exact::stop_is_reversal(F_at, scene_.forcing.rate(ts), sy_.mu_s)) {
      // Moving along F_in but not yet turned onto it when |v| fell to rho_stop: with
      // |F_in| > mu_s >= mu_k the speed stops falling once F_in.e exceeds mu_k (the direction
      // relaxes towards F_in), so the exact law has no stop here: the turn finishes within a
      // displacement O(rho_stop^2) and the mass slides on along F_in, as in the collinear case
      // above (a line orbit perturbed sideways by ~1e-8 reaches rho_stop mid-turn at its
      // reversals). Not differentiable: where the turn ends is not resolved.
      non_differentiable("a turn at vanishing speed with |F_in| > mu_s at t = " +
                         std::to_string(ts) + " (a reversal without stick; not resolved)");
      res_.events.push_back({EventKind::reversal, ts, qs, norm(F_at)});
      t_ = std::min(ts, t_end_);
      if (t_ >= t_end_) return SlideEnd::end;
      return SlideEnd::reversal;
    }
    res_.events.push_back({EventKind::stop, ts, qs, r});
    if (!(r > 1e-9 * std::max(sy_.mu_k, 1e-300)))
      non_differentiable("a stop where |F_in| = mu_k (the speed's fall rate vanishes)");
    t_ = ts;
    if (t_ >= t_end_) { // (the stop falls within round-off of the end)
      t_ = t_end_;
      return SlideEnd::end;
    }
    return SlideEnd::stop;
  }

  struct ExplicitResult {
    bool accepted;
    double h_next;
  };
  // One rkf78 step of h from (t_, x_) with the step's own variation D (Y over the step from the
  // identity), the error of the state alone weighted as Radau's (SlideT::weights) at the scene's
  // rtol (not Radau's transformed one: rkf78's estimate is of its own order).
  ExplicitResult explicit_step(const SlideT& sys, double h, Vec4& x1, M4& D) {
    Aug u{}, err{};
    for (int i = 0; i < 4; ++i) u[i] = x_[i];
    if (jac_)
      for (int i = 0; i < 4; ++i) u[4 + 5 * i] = 1.0;
    SlideT tight = sys;
    tight.rtol = rtol_in_;
    tight.atol = atol_in_;
    const AugSlide aug{&tight, jac_};
    rkf78_.do_step(aug, u, t_, h, err);
    counters_.rhs_calls += 13;
    Vec4 y1, e;
    for (int i = 0; i < 4; ++i) {
      y1[i] = u[i];
      e[i] = err[i];
    }
    const Vec4 w = tight.weights(x_, y1);
    double en = 0.0;
    for (int i = 0; i < 4; ++i) en = std::max(en, std::abs(e[i]) * w[i]);
    if (!std::isfinite(en)) {
      ++counters_.rejected;
      return {false, 0.25 * h};
    }
    const double grow = en > 0.0 ? 0.9 * std::pow(en, -1.0 / 8.0) : 5.0;
    if (en > 1.0) {
      ++counters_.rejected;
      return {false, h * std::max(0.2, grow)};
    }
    ++counters_.steps;
    x1 = y1;
    if (jac_)
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) D(i, j) = u[4 + 4 * i + j];
    return {true, h * std::min(5.0, grow)};
  }

  static constexpr double eps = std::numeric_limits<double>::epsilon();
  static constexpr double explicit_limit = 0.5; // h mu_k / |v| at most: explicit steps
  static constexpr double approach = 2.0;
  static constexpr std::int64_t step_budget = 5'000'000;

  const Scene& scene_;
  const System& sy_;
  bool jac_;
  double rtol_, atol_, rho_stop_factor_, h_out_;
  double rtol_in_, atol_in_; // as asked (rkf78's steps)
  boost::numeric::odeint::runge_kutta_fehlberg78<Aug> rkf78_;
  double t_ = 0.0, t_end_ = 0.0;
  Vec4 x_;
  Sens4 Y_;
  double v_peak_ = 0.0;
  double h_t_ = 0.0;
  RadauCounters counters_;
  std::int64_t search_calls_ = 0;
  PeriodMapResult res_;
};

} // namespace

PeriodMapResult exact_flow_2d(const Scene& scene, double t0, const State& s, double duration,
                              const FlowTolerances& tol) {
  PeriodMapResult r = ExactFlow(scene, tol).run(t0, s, duration);
  r.stats.time_integrated = duration;
  return r;
}

} // namespace coulomb2d::orbits::detail
