#pragma once
// Radau IIA of order 5 (three collocation stages at c = (4 - sqrt 6)/10, (4 + sqrt 6)/10, 1) for
// an N-dimensional system y' = f(s, y), with the derivative of each step map d y1 / d y0 (internal
// differentiation, Bock 1981): the variational equations solved by the same collocation method
// at the same stages, so that a product of step derivatives is the Jacobian of the computed flow.
//
// The step: Hairer and Wanner, Solving Ordinary Differential Equations II (2nd ed., Sec. IV.8,
// RADAU5): the simplified Newton iteration on the stage increments Z with the Jacobian at the
// step start (here on the untransformed 3N x 3N system with Eigen's LU: N <= 5), RADAU5's
// convergence monitor, the starting values from the previous step's collocation polynomial, the
// embedded error estimate (u1/h I - J)^-1 [f(y0) + (d1 Z1 + d2 Z2 + d3 Z3)/h] (ESTRAD, refined
// after a rejection) and the step-size rule h/quot, quot = err^(1/4)/fac within [1/8, 5].
// The step derivative: differentiating Z_i = h sum_j a_ij f(y0 + Z_j) gives
//   (I - h (A x I) diag(J_1, J_2, J_3)) dZ = h (A x I) [J_1; J_2; J_3],   D = I + dZ_3,
// with J_i the exact Jacobian at the converged stages (one 3N x 3N LU per accepted step).
// (The solver's own Radau5, solver/src/radau5.hpp, is 4-dimensional without derivatives: the
// periodic-orbit flows need 5 dimensions in sigma and the step derivatives.)
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace coulomb2d::orbits::detail {

struct RadauCounters {
  std::int64_t rhs_calls = 0;
  std::int64_t jacobians = 0;
  std::int64_t steps = 0;
  std::int64_t rejected = 0;
};

/// Sys must provide
///   void f(double s, const Vec& y, Vec& dy) const;
///   void jac(double s, const Vec& y, double h, const Vec& f0, Mat& J) const;  (Newton's matrix)
///   void jac_exact(double s, const Vec& y, Mat& J) const;                     (step derivative)
///   Vec weights(const Vec& y0, const Vec& y1) const;  1 / (atol_i + rtol_i |y_i|), per component
template <int N, class Sys> class RadauIIA {
public:
  using Vec = Eigen::Matrix<double, N, 1>;
  using Mat = Eigen::Matrix<double, N, N>;
  using Big = Eigen::Matrix<double, 3 * N, 3 * N>;
  using BigVec = Eigen::Matrix<double, 3 * N, 1>;

  RadauIIA(const Sys& sys, double rtol, RadauCounters& counters)
      : sys_(&sys), counters_(&counters) {
    fnewt_ = std::max(10.0 * eps / rtol, std::min(0.03, std::sqrt(rtol)));
  }

  /// Forget the previous step (a jump in the state: an event, a change of variables).
  void reset() {
    have_cont_ = false;
    first_ = true;
    reject_ = false;
  }

  struct Result {
    bool accepted = false;
    double h_next = 0.0; ///< the proposal for the next attempt
    double err = 0.0;    ///< the scaled error estimate (accepted: < 1)
  };

  /// One attempted step of size h from (s, y): when accepted, y1 = y(s + h) and, if D is not
  /// null, *D = d y1 / d y. `force` accepts the step whatever its error estimate (a step of a
  /// prescribed length, e.g. one that lands on an end time) as long as Newton converges.
  Result try_step(double s, const Vec& y, double h, Vec& y1, Mat* D, bool force = false) {
    Result r;
    Vec f0;
    sys_->f(s, y, f0);
    ++counters_->rhs_calls;
    Mat J0;
    sys_->jac(s, y, h, f0, J0);
    ++counters_->jacobians;
    if (!J0.allFinite()) {
      r.h_next = 0.5 * h;
      return fail(r);
    }
    Big E;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        E.template block<N, N>(N * i, N * j) = -h * a[i][j] * J0;
        if (i == j) E.template block<N, N>(N * i, N * j) += Mat::Identity();
      }
    const Eigen::PartialPivLU<Big> lu(E);
    const Vec w0 = sys_->weights(y, y);

    // starting values: the previous step's collocation polynomial at s + c_i h, else zero
    BigVec Z = BigVec::Zero();
    if (have_cont_ && s == s_cont_) {
      for (int i = 0; i < 3; ++i) {
        const double x = 1.0 + c[i] * h / h_cont_; // in units of the previous step
        Z.template segment<N>(N * i) = cont(x) - cont(1.0);
      }
    }
    double faccon = std::pow(std::max(faccon_, eps), 0.8);
    double dynold = 0.0, thqold = 0.0, theta = 1e-3;
    int newt = 0;
    BigVec F;
    while (true) {
      if (newt >= max_newton) {
        r.h_next = 0.5 * h;
        return fail(r);
      }
      for (int i = 0; i < 3; ++i) {
        Vec fi;
        sys_->f(s + c[i] * h, y + Z.template segment<N>(N * i), fi);
        F.template segment<N>(N * i) = fi;
      }
      counters_->rhs_calls += 3;
      if (!F.allFinite()) {
        r.h_next = 0.5 * h;
        return fail(r);
      }
      BigVec R = -Z;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          R.template segment<N>(N * i) += h * a[i][j] * F.template segment<N>(N * j);
      const BigVec dZ = lu.solve(R);
      ++newt;
      double dyno = 0.0;
      for (int i = 0; i < 3; ++i)
        dyno += (dZ.template segment<N>(N * i).cwiseProduct(w0)).squaredNorm();
      dyno = std::sqrt(dyno / (3.0 * N));
      if (newt > 1 && newt < max_newton) {
        const double thq = dyno / dynold;
        theta = newt == 2 ? thq : std::sqrt(thq * thqold);
        thqold = thq;
        if (!(theta < 0.99)) {
          r.h_next = 0.5 * h;
          return fail(r);
        }
        faccon = theta / (1.0 - theta);
        double dyth = faccon * dyno / fnewt_;
        for (int k = 0; k < max_newton - 1 - newt; ++k) dyth *= theta;
        if (dyth >= 1.0) {
          const double qnewt = std::clamp(dyth, 1e-4, 20.0);
          r.h_next = 0.8 * h * std::pow(qnewt, -1.0 / (4.0 + max_newton - 1 - newt));
          return fail(r);
        }
      }
      dynold = std::max(dyno, eps);
      Z += dZ;
      if (!std::isfinite(dyno) || !Z.allFinite()) {
        r.h_next = 0.5 * h;
        return fail(r);
      }
      if (faccon * dyno <= fnewt_) break;
    }
    faccon_ = faccon;

    // the error estimate (ESTRAD)
    const Vec z1 = Z.template segment<N>(0), z2 = Z.template segment<N>(N),
              z3 = Z.template segment<N>(2 * N);
    Mat E1 = (u1 / h) * Mat::Identity() - J0;
    const Eigen::PartialPivLU<Mat> lu1(E1);
    const Vec g = (d1 * z1 + d2 * z2 + d3 * z3) / h;
    Vec e = lu1.solve(Vec(f0 + g));
    const Vec w = sys_->weights(y, Vec(y + z3));
    double err = std::max(std::sqrt(e.cwiseProduct(w).squaredNorm() / N), 1e-10);
    if (err >= 1.0 && (first_ || reject_)) {
      Vec fx;
      sys_->f(s, Vec(y + e), fx);
      ++counters_->rhs_calls;
      e = lu1.solve(Vec(fx + g));
      err = std::max(std::sqrt(e.cwiseProduct(w).squaredNorm() / N), 1e-10);
    }
    r.err = err;
    const double fac = std::min(safety, safety * (1 + 2 * max_newton) / (newt + 2 * max_newton));
    double quot = std::clamp(std::sqrt(std::sqrt(err)) / fac, 0.125, 5.0);
    double h_new = h / quot;
    if (!(err < 1.0) && !force) {
      r.h_next = first_ ? 0.1 * h : h_new;
      return fail(r);
    }
    if (!first_ && !force) { // Gustafsson's predictive controller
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
    y1 = y + z3;
    if (D) {
      // the step derivative from the exact Jacobians at the converged stages
      Mat Ji[3];
      for (int i = 0; i < 3; ++i) {
        sys_->jac_exact(s + c[i] * h, Vec(y + Z.template segment<N>(N * i)), Ji[i]);
        ++counters_->jacobians;
      }
      Big G;
      Eigen::Matrix<double, 3 * N, N> B;
      for (int i = 0; i < 3; ++i) {
        B.template block<N, N>(N * i, 0).setZero();
        for (int j = 0; j < 3; ++j) {
          G.template block<N, N>(N * i, N * j) = -h * a[i][j] * Ji[j];
          if (i == j) G.template block<N, N>(N * i, N * j) += Mat::Identity();
          B.template block<N, N>(N * i, 0) += h * a[i][j] * Ji[j];
        }
      }
      const Eigen::Matrix<double, 3 * N, N> dZ = Eigen::PartialPivLU<Big>(G).solve(B);
      *D = Mat::Identity() + dZ.template block<N, N>(2 * N, 0);
    }
    // the collocation polynomial through (0, 0), (c1, Z1), (c2, Z2), (1, Z3): the predictor
    cz_[0] = z1;
    cz_[1] = z2;
    cz_[2] = z3;
    have_cont_ = true;
    s_cont_ = s + h;
    h_cont_ = h;
    ++counters_->steps;
    r.accepted = true;
    r.h_next = h_new;
    return r;
  }

private:
  Result fail(Result r) {
    reject_ = true;
    ++counters_->rejected;
    r.accepted = false;
    return r;
  }
  // The collocation polynomial of the previous step at x (in its own units: 0 start, 1 end).
  Vec cont(double x) const {
    // Lagrange basis on the nodes 0, c1, c2, 1; the value at node 0 is 0
    const double n[4] = {0.0, c[0], c[1], 1.0};
    Vec out = Vec::Zero();
    for (int k = 1; k < 4; ++k) {
      double l = 1.0;
      for (int m = 0; m < 4; ++m)
        if (m != k) l *= (x - n[m]) / (n[k] - n[m]);
      out += l * cz_[k - 1];
    }
    return out;
  }

  static constexpr double eps = 2.220446049250313e-16;
  static constexpr int max_newton = 7;
  static constexpr double safety = 0.9;
  static constexpr double sq6 = 2.449489742783178098;
  static constexpr double c[3] = {(4.0 - sq6) / 10.0, (4.0 + sq6) / 10.0, 1.0};
  static constexpr double a[3][3] = {
      {(88.0 - 7.0 * sq6) / 360.0, (296.0 - 169.0 * sq6) / 1800.0, (-2.0 + 3.0 * sq6) / 225.0},
      {(296.0 + 169.0 * sq6) / 1800.0, (88.0 + 7.0 * sq6) / 360.0, (-2.0 - 3.0 * sq6) / 225.0},
      {(16.0 - sq6) / 36.0, (16.0 + sq6) / 36.0, 1.0 / 9.0}};
  static constexpr double d1 = -(13.0 + 7.0 * sq6) / 3.0, d2 = (-13.0 + 7.0 * sq6) / 3.0,
                          d3 = -1.0 / 3.0;
  static constexpr double p1 = 4.326748710922225, p2 = 2.080083823051904; // 81^(1/3), 9^(1/3)
  static constexpr double u1 = 30.0 / (6.0 + p1 - p2);

  const Sys* sys_;
  RadauCounters* counters_;
  double fnewt_;
  double faccon_ = 1.0;
  bool first_ = true, reject_ = false;
  double h_acc_ = 0.0, erracc_ = 0.01;
  bool have_cont_ = false;
  double s_cont_ = 0.0, h_cont_ = 1.0;
  Vec cz_[3];
};

} // namespace coulomb2d::orbits::detail
