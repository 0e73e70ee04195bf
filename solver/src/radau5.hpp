#pragma once
// Radau IIA of order 5 for an N-dimensional system y' = f(y, t) (N = 4: a slide in t; N = 5: the
// approach to a stop in the variable sigma, exact_event.cpp): the algorithm of Hairer and
// Wanner's RADAU5 (Solving Ordinary Differential Equations II, 2nd ed., Sec. IV.8): three
// collocation stages at c = (4 - sqrt 6)/10, (4 + sqrt 6)/10, 1; the simplified Newton iteration
// on the stage system transformed by T (one real and one complex N x N LU per step, or for a
// 4-D second-order system's Jacobian 2x2 Schur-complement solves); the starting
// values from the previous step's collocation polynomial; the embedded error estimate
// (I - h gamma0 J)^-1 [f(y0) + (d1 Z1 + d2 Z2 + d3 Z3)/h] of ESTRAD; a tolerance transformation
// (rtol -> 0.2 rtol^(4/5), for a global error proportional to rtol: RADAU5's 0.1 rtol^(2/3) is
// for the local one); Gustafsson's predictive step-size controller. Internal to solver/src
// (the exact event solver's stiff slides and stiff approaches: exact_event.cpp). For N = 4 the
// arithmetic is that of the 4-D version it generalises (same steps, same bits).
//
// Why here: a slide at speed |v| has the friction-direction relaxation rate mu_k/|v|
// (docs/physics.md, exact law): explicit steps are limited to about |v|/(2 mu_k) however smooth the
// motion, and the start of a slide from rest (|v| ~ tau^2 after a breakaway at |F_in| = mu_s =
// mu_k) is singular. Radau IIA is L-stable and stiffly accurate; its Newton iteration converges to
// the stage solution whatever the Jacobian's quality, so an approximate Jacobian at rest costs
// iterations, not accuracy.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace coulomb2d::detail {

template <int N> using VecN = std::array<double, N>;
template <int N> using MatN = std::array<std::array<double, N>, N>;
using Vec4 = VecN<4>;
using Mat4 = MatN<4>;

/// A complex number with plain arithmetic: std::complex's operators guard against NaN and
/// overflow by a library call (__muldc3, __divdc3), 20 % of a stiff step in the profile; the
/// numbers here are O(1/h) pivots and O(1) data.
struct Cx {
  double re = 0.0, im = 0.0;
  constexpr Cx() = default;
  constexpr Cx(double r, double i = 0.0) : re(r), im(i) {}
  friend constexpr Cx operator*(Cx a, Cx b) {
    return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
  }
  friend constexpr Cx operator-(Cx a, Cx b) { return {a.re - b.re, a.im - b.im}; }
  friend constexpr Cx operator+(Cx a, Cx b) { return {a.re + b.re, a.im + b.im}; }
  constexpr Cx& operator*=(Cx b) { return *this = *this * b; }
  constexpr Cx& operator-=(Cx b) { return *this = *this - b; }
  constexpr Cx& operator+=(Cx b) {
    re += b.re;
    im += b.im;
    return *this;
  }
  friend constexpr Cx operator-(Cx a) { return {-a.re, -a.im}; }
  friend constexpr bool operator==(Cx a, Cx b) { return a.re == b.re && a.im == b.im; }
};

/// Dense LU with partial pivoting of an N x N matrix (real or complex).
template <class T, int N = 4> class LuN {
public:
  T a[N][N]{};
  /// a = g I - J, factored (a Radau step's matrices); false when singular
  bool factor(T g, const MatN<N>& J) {
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) a[i][j] = T(-J[i][j]);
    for (int i = 0; i < N; ++i) a[i][i] += g;
    return factor();
  }
  bool factor() {
    for (int i = 0; i < N; ++i) piv_[i] = i;
    for (int k = 0; k < N; ++k) {
      int p = k;
      for (int i = k + 1; i < N; ++i)
        if (magnitude(a[i][k]) > magnitude(a[p][k])) p = i;
      if (a[p][k] == T(0)) return false;
      if (p != k) {
        for (int j = 0; j < N; ++j) std::swap(a[p][j], a[k][j]);
        std::swap(piv_[p], piv_[k]);
      }
      inv_[k] = reciprocal(a[k][k]);
      for (int i = k + 1; i < N; ++i) {
        a[i][k] *= inv_[k];
        for (int j = k + 1; j < N; ++j) a[i][j] -= a[i][k] * a[k][j];
      }
    }
    return true;
  }
  void solve(T b[N]) const {
    T y[N];
    for (int i = 0; i < N; ++i) {
      y[i] = b[piv_[i]];
      for (int j = 0; j < i; ++j) y[i] -= a[i][j] * y[j];
    }
    for (int i = N - 1; i >= 0; --i) {
      for (int j = i + 1; j < N; ++j) y[i] -= a[i][j] * y[j];
      y[i] *= inv_[i];
    }
    for (int i = 0; i < N; ++i) b[i] = y[i];
  }

private:
  // (a reciprocal per pivot, then multiplications)
  static double magnitude(double x) { return std::abs(x); }
  static double magnitude(Cx z) { return std::abs(z.re) + std::abs(z.im); }
  static double reciprocal(double x) { return 1.0 / x; }
  static Cx reciprocal(Cx z) {
    const double n = z.re * z.re + z.im * z.im;
    return {z.re / n, -z.im / n};
  }
  int piv_[N]{};
  T inv_[N]{};
};
template <class T> using Lu4 = LuN<T, 4>;

/// The same solve for a second-order system's matrix g I - J with J = [[0, I], [K, D]] (y = (q,
/// v), q' = v: the exact model's slides, whatever its forces): by the Schur complement on the
/// velocity block, x_q = (b_q + x_v)/g and (g I - D - K/g) x_v = b_v + K b_q/g, a 2x2 solve
/// (Cramer's rule) instead of the 4x4 LU. The Schur complement is well conditioned when g I - J is.
template <class T> class SecondOrderSolve {
public:
  /// false when g I - J is singular (to round-off)
  bool factor(T g, const Mat4& J) {
    g_inv_ = reciprocal(g);
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) {
        k_[i][j] = T(J[2 + i][j]);
        m_[i][j] = T(-J[2 + i][2 + j]) - k_[i][j] * g_inv_;
      }
    m_[0][0] += g;
    m_[1][1] += g;
    const T det = m_[0][0] * m_[1][1] - m_[0][1] * m_[1][0];
    if (det == T(0)) return false;
    det_inv_ = reciprocal(det);
    return true;
  }
  void solve(T b[4]) const {
    const T bq0 = b[0] * g_inv_, bq1 = b[1] * g_inv_;
    T r0 = b[2], r1 = b[3];
    r0 += k_[0][0] * bq0;
    r0 += k_[0][1] * bq1;
    r1 += k_[1][0] * bq0;
    r1 += k_[1][1] * bq1;
    const T v0 = (m_[1][1] * r0 - m_[0][1] * r1) * det_inv_;
    const T v1 = (m_[0][0] * r1 - m_[1][0] * r0) * det_inv_;
    b[0] = bq0 + v0 * g_inv_;
    b[1] = bq1 + v1 * g_inv_;
    b[2] = v0;
    b[3] = v1;
  }
  /// J = [[0, I], [K, D]] exactly (the entries a second-order system's Jacobian sets)
  static bool applies(const Mat4& J) {
    return J[0][0] == 0.0 && J[0][1] == 0.0 && J[1][0] == 0.0 && J[1][1] == 0.0 && J[0][2] == 1.0 &&
           J[0][3] == 0.0 && J[1][2] == 0.0 && J[1][3] == 1.0;
  }

private:
  static double reciprocal(double x) { return 1.0 / x; }
  static Cx reciprocal(Cx z) {
    const double n = z.re * z.re + z.im * z.im;
    return {z.re / n, -z.im / n};
  }
  T g_inv_{}, det_inv_{};
  T k_[2][2]{}, m_[2][2]{};
};

struct RadauStats {
  std::int64_t rhs_calls = 0;
  std::int64_t newton_iterations = 0;
  std::int64_t decompositions = 0; ///< Jacobians with their two LU decompositions
};

/// F: void(const Vec& y, Vec& f, double t).
/// Jac: void(const Vec& y, double t, double h, const Vec& f, Mat& J): J at (y, t), with f the
/// right-hand side at the step start (f(y, t) when the step has no prediction, which includes a
/// start from rest: the one case where SlipJacobian uses f) and h the step being attempted.
template <class F, class Jac, int N = 4> class Radau5 {
public:
  using Vec = VecN<N>;
  using Mat = MatN<N>;
  Radau5(F f, Jac jac, double rtol, double atol, RadauStats& stats)
      : f_(f), jac_(jac), stats_(&stats) {
    const double q = atol / rtol;
    // The tolerance transformation for a global error proportional to rtol. RADAU5's
    // 0.1 rtol^(2/3) makes the local error proportional to rtol (the order-5 solution's error
    // against the order-3 estimate: err ~ tol^(6/4)); over a fixed interval the steps number
    // ~ tol^(-1/4), so the global error goes like tol^(5/4): with 0.1 rtol^(2/3) it grew from
    // 1.4 to 32 rtol between rtol 1e-4 and 1e-12 on the harmonic test, while the explicit steps'
    // stays below rtol. tol = 0.2 rtol^(4/5) gives 0.71 ... 0.75 rtol there at every rtol
    // (1.5 at 1e-12, round-off) (tests/solver/test_radau5.cpp).
    rtol_ = 0.2 * std::pow(rtol, 0.8);
    atol_ = rtol_ * q;
    fnewt_ = std::max(10.0 * eps / rtol_, std::min(0.03, std::sqrt(rtol_)));
  }

  /// Forget the previous step (another stepper ran in between): no predictor, fresh controller.
  void reset() {
    have_cont_ = false;
    first_ = true;
    reject_ = false;
    reuse_ = false;
  }

  /// One attempted step of size h from (y, t): true with y1 = y(t + h). Either way h_next is the
  /// proposal for the next attempt.
  bool try_step(const Vec& y, double t, Vec& y1, double h, double& h_next) {
    Vec f0;
    f_(y, f0, t);
    ++stats_->rhs_calls;
    return try_step(y, t, f0, y1, h, h_next);
  }
  /// The same with f0 = f(y, t) given.
  bool try_step(const Vec& y, double t, const Vec& f0, Vec& y1, double h, double& h_next) {
    const double fac1 = u1 / h, alphn = alpha / h, betan = beta / h;
    Vec inv_scal; // 1 / (atol + rtol |y|)
    for (int i = 0; i < N; ++i) inv_scal[i] = 1.0 / (atol_ + rtol_ * std::abs(y[i]));

    // Starting values: the collocation polynomial of the previous step, else zero.
    Vec z1{}, z2{}, z3{}, w1{}, w2{}, w3{}; // Z (stage increments) and W = T^-1 Z
    const bool predicted = have_cont_ && t == t_cont_;
    if (predicted) {
      const double c3q = h / h_cont_, c1q = c1 * c3q, c2q = c2 * c3q;
      for (int i = 0; i < N; ++i) {
        const double k1 = cont_[1][i], k2 = cont_[2][i], k3 = cont_[3][i];
        z1[i] = c1q * (k1 + (c1q - c2m1) * (k2 + (c1q - c1m1) * k3));
        z2[i] = c2q * (k1 + (c2q - c2m1) * (k2 + (c2q - c1m1) * k3));
        z3[i] = c3q * (k1 + (c3q - c2m1) * (k2 + (c3q - c1m1) * k3));
        w1[i] = ti11 * z1[i] + ti12 * z2[i] + ti13 * z3[i];
        w2[i] = ti21 * z1[i] + ti22 * z2[i] + ti23 * z3[i];
        w3[i] = ti31 * z1[i] + ti32 * z2[i] + ti33 * z3[i];
      }
    }
    // RADAU5's reuse: the previous step's matrices when h is unchanged and its Newton iteration
    // contracted fast (theta <= 1e-3); else a fresh Jacobian and two LUs. The Jacobian is taken
    // at the predicted second stage (t + c2 h) when there is a prediction, else at the step
    // start: the simplified Newton iteration contracts with the distance between the Jacobian
    // used and the stages' ones, and a slide's friction direction turns along the step.
    if (!(reuse_ && h == h_lu_)) {
      Mat J;
      if (predicted) {
        Vec y2;
        for (int i = 0; i < N; ++i) y2[i] = y[i] + z2[i];
        jac_(y2, t + c2 * h, h, f0, J);
      } else {
        jac_(y, t, h, f0, J);
      }
      ++stats_->decompositions;
      if constexpr (N == 4) second_order_ = SecondOrderSolve<double>::applies(J);
      if (!factor(J, fac1, Cx(alphn, betan))) {
        reuse_ = false;
        h_next = 0.5 * h;
        return false;
      }
      h_lu_ = h;
    }
    reuse_ = false;

    // The simplified Newton iteration (RADAU5's convergence monitor: theta, faccon).
    double faccon = std::pow(std::max(faccon_, eps), 0.8);
    double dynold = 0.0, thqold = 0.0, theta = 1e-3; // (RADAU5: theta = thet at the start)
    int newt = 0;
    while (true) {
      if (newt >= max_newton) {
        h_next = 0.5 * h;
        return fail();
      }
      Vec a1, a2, a3, x;
      for (int i = 0; i < N; ++i) x[i] = y[i] + z1[i];
      f_(x, a1, t + c1 * h);
      for (int i = 0; i < N; ++i) x[i] = y[i] + z2[i];
      f_(x, a2, t + c2 * h);
      for (int i = 0; i < N; ++i) x[i] = y[i] + z3[i];
      f_(x, a3, t + h);
      stats_->rhs_calls += 3;
      ++stats_->newton_iterations;
      double r1[N];
      Cx r2[N];
      for (int i = 0; i < N; ++i) {
        const double b1 = ti11 * a1[i] + ti12 * a2[i] + ti13 * a3[i];
        const double b2 = ti21 * a1[i] + ti22 * a2[i] + ti23 * a3[i];
        const double b3 = ti31 * a1[i] + ti32 * a2[i] + ti33 * a3[i];
        r1[i] = b1 - w1[i] * fac1;
        r2[i] = {b2 - w2[i] * alphn + w3[i] * betan, b3 - w3[i] * alphn - w2[i] * betan};
      }
      solve(r1);
      solve(r2);
      ++newt;
      double dyno = 0.0;
      for (int i = 0; i < N; ++i) {
        const double n1 = r1[i] * inv_scal[i], n2 = r2[i].re * inv_scal[i],
                     n3 = r2[i].im * inv_scal[i];
        dyno += n1 * n1 + n2 * n2 + n3 * n3;
      }
      dyno = std::sqrt(dyno / (3.0 * N));
      if (newt > 1 && newt < max_newton) {
        const double thq = dyno / dynold;
        theta = newt == 2 ? thq : std::sqrt(thq * thqold);
        thqold = thq;
        if (!(theta < 0.99)) { // diverging: halve the step
          h_next = 0.5 * h;
          return fail();
        }
        faccon = theta / (1.0 - theta);
        double dyth = faccon * dyno / fnewt_;
        for (int k = 0; k < max_newton - 1 - newt; ++k) dyth *= theta;
        if (dyth >= 1.0) { // would not converge within max_newton: a shorter step
          const double qnewt = std::clamp(dyth, 1e-4, 20.0);
          h_next = 0.8 * h * std::pow(qnewt, -1.0 / (4.0 + max_newton - 1 - newt));
          return fail();
        }
      }
      dynold = std::max(dyno, eps);
      for (int i = 0; i < N; ++i) {
        w1[i] += r1[i];
        w2[i] += r2[i].re;
        w3[i] += r2[i].im;
        z1[i] = t11 * w1[i] + t12 * w2[i] + t13 * w3[i];
        z2[i] = t21 * w1[i] + t22 * w2[i] + t23 * w3[i];
        z3[i] = t31 * w1[i] + w2[i];
      }
      if (!std::isfinite(dyno)) {
        h_next = 0.5 * h;
        return fail();
      }
      if (faccon * dyno <= fnewt_) break;
    }
    faccon_ = faccon;

    // The error estimate (ESTRAD), refined with one more f evaluation after a rejection.
    double e[N];
    Vec g;
    for (int i = 0; i < N; ++i) {
      g[i] = (d1 * z1[i] + d2 * z2[i] + d3 * z3[i]) / h;
      e[i] = g[i] + f0[i];
    }
    solve(e);
    double err = scaled_norm(e, inv_scal);
    if (err >= 1.0 && (first_ || reject_)) {
      Vec x, fx;
      for (int i = 0; i < N; ++i) x[i] = y[i] + e[i];
      f_(x, fx, t);
      ++stats_->rhs_calls;
      for (int i = 0; i < N; ++i) e[i] = fx[i] + g[i];
      solve(e);
      err = scaled_norm(e, inv_scal);
    }
    const double fac = std::min(safety, safety * (1 + 2 * max_newton) / (newt + 2 * max_newton));
    // the new step within h/5 ... 8 h
    double quot = std::clamp(std::sqrt(std::sqrt(err)) / fac, 0.125, 5.0);
    double h_new = h / quot;
    if (!(err < 1.0)) {
      h_next = first_ ? 0.1 * h : h_new;
      return fail();
    }
    if (!first_) { // Gustafsson's predictive controller
      const double facgus =
          std::clamp(h_acc_ / h * std::sqrt(err / std::sqrt(erracc_)) / safety, 0.125, 5.0);
      quot = std::max(quot, facgus);
      h_new = h / quot;
    }
    h_acc_ = h;
    erracc_ = std::max(0.01, err);
    if (reject_) h_new = std::min(h_new, h);
    first_ = false;
    reject_ = false;
    // y1 and the collocation polynomial (the next step's predictor)
    for (int i = 0; i < N; ++i) {
      y1[i] = y[i] + z3[i];
      cont_[1][i] = (z2[i] - z3[i]) / c2m1;
      const double ak = (z1[i] - z2[i]) / c1mc2;
      const double acont3 = (ak - z1[i] / c1) / c2;
      cont_[2][i] = (ak - cont_[1][i]) / c1m1;
      cont_[3][i] = cont_[2][i] - acont3;
    }
    have_cont_ = true;
    t_cont_ = t + h;
    h_cont_ = h;
    // keep h (and the matrices) when the change would be small (RADAU5's quot1 = 1, quot2 = 1.2)
    const double q = h_new / h;
    if (theta <= 1e-3 && q >= 1.0 && q <= 1.2) {
      h_next = h;
      reuse_ = true;
    } else {
      h_next = h_new;
    }
    return true;
  }

private:
  // The real matrix fac1 I - J and the complex (alphn + i betan) I - J, factored.
  bool factor(const Mat& J, double fac1, Cx g2) {
    if constexpr (N == 4)
      if (second_order_) return s1_.factor(fac1, J) && s2_.factor(g2, J);
    return e1_.factor(fac1, J) && e2_.factor(g2, J);
  }
  void solve(double b[N]) const {
    if constexpr (N == 4)
      if (second_order_) return s1_.solve(b);
    e1_.solve(b);
  }
  void solve(Cx b[N]) const {
    if constexpr (N == 4)
      if (second_order_) return s2_.solve(b);
    e2_.solve(b);
  }

  bool fail() {
    reject_ = true;
    return false;
  }
  static double scaled_norm(const double e[N], const Vec& inv_scal) {
    double s = 0.0;
    for (int i = 0; i < N; ++i) s += (e[i] * inv_scal[i]) * (e[i] * inv_scal[i]);
    return std::max(std::sqrt(s / N), 1e-10);
  }

  static constexpr double eps = 2.220446049250313e-16;
  static constexpr int max_newton = 7;
  static constexpr double safety = 0.9;
  // c, c - 1, the error-estimate weights d, and the eigenvalues of A^-1: gamma0 = u1 (real) and
  // alpha +- i beta (Hairer's constants; sqrt 6 = 2.449489742783178, 81^(1/3), 9^(1/3)).
  static constexpr double sq6 = 2.449489742783178098;
  static constexpr double c1 = (4.0 - sq6) / 10.0, c2 = (4.0 + sq6) / 10.0;
  static constexpr double c1m1 = c1 - 1.0, c2m1 = c2 - 1.0, c1mc2 = c1 - c2;
  static constexpr double d1 = -(13.0 + 7.0 * sq6) / 3.0, d2 = (-13.0 + 7.0 * sq6) / 3.0,
                          d3 = -1.0 / 3.0;
  static constexpr double p1 = 4.326748710922225, p2 = 2.080083823051904; // 81^(1/3), 9^(1/3)
  static constexpr double u1 = 30.0 / (6.0 + p1 - p2);
  static constexpr double alpha0 = (12.0 - p1 + p2) / 60.0,
                          beta0 = (p1 + p2) * 1.7320508075688772 / 60.0;
  static constexpr double alpha = alpha0 / (alpha0 * alpha0 + beta0 * beta0);
  static constexpr double beta = beta0 / (alpha0 * alpha0 + beta0 * beta0);
  // T and T^-1, which bring A^-1 to block-diagonal form (RADAU5's T11 ... TI33)
  static constexpr double t11 = .091232394870892942792, t12 = -.14125529502095420843,
                          t13 = -.030029194105147424492, t21 = .24171793270710701896,
                          t22 = .20412935229379993199, t23 = .38294211275726193779,
                          t31 = .96604818261509293619;
  static constexpr double ti11 = 4.325579890063155351, ti12 = .33919925181580986954,
                          ti13 = .54177053993587487119, ti21 = -4.1787185915519047273,
                          ti22 = -.32768282076106238708, ti23 = .47662355450055045196,
                          ti31 = -.50287263494578687595, ti32 = 2.5719269498556054292,
                          ti33 = -.59603920482822492497;

  F f_;
  Jac jac_;
  RadauStats* stats_;
  double rtol_, atol_, fnewt_;
  double faccon_ = 1.0;
  bool first_ = true, reject_ = false;
  double h_acc_ = 0.0, erracc_ = 0.01;
  bool have_cont_ = false;
  double t_cont_ = 0.0, h_cont_ = 1.0;
  Vec cont_[4]{}; // (index 1 ... 3: the collocation polynomial)
  LuN<double, N> e1_;
  LuN<Cx, N> e2_;
  SecondOrderSolve<double> s1_;
  SecondOrderSolve<Cx> s2_;
  bool second_order_ = false;
  double h_lu_ = 0.0;
  bool reuse_ = false;
};

} // namespace coulomb2d::detail
