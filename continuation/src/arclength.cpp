// Pseudo-arclength continuation with step-size control and the refinement of special points by
// bisection on the chord (arclength.hpp). Eigen stays in this file.
#include "coulomb2d/continuation/arclength.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace coulomb2d::continuation {

const char* to_string(SpecialKind k) {
  switch (k) {
  case SpecialKind::label:
    return "label";
  case SpecialKind::test:
    return "test";
  case SpecialKind::fold:
    return "fold";
  case SpecialKind::branch:
    return "branch";
  }
  return "?";
}

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

double sign(double v) {
  return v > 0.0 ? 1.0 : v < 0.0 ? -1.0 : 0.0;
}

struct Corrected {
  bool ok = false;
  std::string why;
  VectorXd x;
  MatrixXd J; ///< n x (n + 1) at x
  int iterations = 0;
};

class Continuer {
public:
  Continuer(Problem& problem, const Options& o) : P_(problem), o_(o), n_(problem.dimension()) {
    dir_ = o_.to >= o_.from ? 1.0 : -1.0;
    if (o_.ds_max <= 0.0) o_.ds_max = std::abs(o_.to - o_.from) / 50.0;
    if (!(o_.ds_max > 0.0)) o_.ds_max = 1e-2;
    if (o_.ds <= 0.0) o_.ds = o_.ds_max / 4.0;
    o_.ds = std::min(o_.ds, o_.ds_max);
    if (o_.ds_min <= 0.0) o_.ds_min = o_.ds_max * 1e-6;
  }

  Branch run(const Vector& u0) {
    // the first point at p = from
    VectorXd x0 = join(u0, o_.from);
    auto first = fixed(x0, o_.from);
    if (!first.ok) return stop("at p = " + num(o_.from) + " (the first point): " + first.why);
    VectorXd t0 = VectorXd::Zero(n_ + 1);
    t0[n_] = dir_;
    BranchPoint p0 = make_point(first, t0, 0.0);
    if (!p0.observation.ok)
      return stop("at p = " + num(o_.from) + " (the first point): " + p0.observation.message);
    b_.points.push_back(std::move(p0));

    double ds = o_.ds;
    int at_min = 0;
    while (true) {
      const BranchPoint& last = b_.points.back();
      if (static_cast<int>(b_.points.size()) >= o_.max_points)
        return stop("stopped after " + std::to_string(b_.points.size()) + " points at p = " +
                    num(last.p) + " before reaching p = " + num(o_.to) + " (max_points)");
      const VectorXd x = join(last.u, last.p);
      const VectorXd t = Eigen::Map<const VectorXd>(last.tangent.data(), n_ + 1);
      const double ds_first = ds;
      Corrected c;
      std::string why;
      while (true) {
        const VectorXd pred = x + ds * t;
        c = correct(pred, t, pred);
        if (c.ok) break;
        why = c.why;
        ++b_.stats.rejected_steps;
        ds *= 0.5;
        if (ds < o_.ds_min) break;
      }
      bool fallback = false;
      if (!c.ok) {
        // the problem's own solver at a fixed parameter a first step ahead
        const VectorXd pred = x + ds_first * t;
        std::string fb_why;
        ++b_.stats.fallbacks;
        const auto u = P_.solve_at(pred[n_], to_vec(pred.head(n_)), fb_why);
        if (u) c = fixed(join(*u, pred[n_]), pred[n_]);
        if (!u || !c.ok)
          return stop("at p = " + num(last.p) + " (after " + std::to_string(b_.points.size()) +
                      " points): the arclength corrector failed at every step down to " +
                      num(o_.ds_min) + " (" + why + "), and so did the solver at fixed p = " +
                      num(pred[n_]) + " (" + (u ? c.why : fb_why) + ")");
        fallback = true;
        ds = ds_first;
      }
      BranchPoint next = make_point(c, t, last.sigma + (c.x - x).norm());
      next.fallback = fallback;
      if (!next.observation.ok)
        return stop("at p = " + num(next.p) + ": " + next.observation.message);

      const bool beyond = (next.p - o_.to) * dir_ >= 0.0;
      const bool back = (next.p - o_.from) * dir_ < 0.0;
      if (beyond) {
        // the last point at p = to exactly, from the chord between the two points
        const double f = (o_.to - last.p) / (next.p - last.p);
        const VectorXd guess = x + f * (c.x - x);
        Corrected e = fixed(guess, o_.to);
        if (!e.ok) return stop("at p = " + num(o_.to) + " (the last point): " + e.why);
        BranchPoint end = make_point(e, t, last.sigma + (e.x - x).norm());
        if (!end.observation.ok)
          return stop("at p = " + num(o_.to) + " (the last point): " + end.observation.message);
        specials(b_.points.size() - 1, end);
        b_.points.push_back(std::move(end));
        b_.complete = true;
        return std::move(b_);
      }
      specials(b_.points.size() - 1, next);
      b_.points.push_back(std::move(next));
      if (back)
        return stop("the branch turned back and left the interval at p = " + num(o_.from) +
                    " (a fold: see the special points) before reaching p = " + num(o_.to));
      if (ds <= 2.0 * o_.ds_min) {
        if (++at_min >= o_.max_steps_at_min)
          return stop("at p = " + num(b_.points.back().p) +
                      " the branch does not advance: " + std::to_string(at_min) +
                      " steps in a row at the smallest step " + num(o_.ds_min) +
                      " (a nonsmooth point where the solution may cease to exist)");
      } else {
        at_min = 0;
      }
      // step-size control
      if (!fallback) {
        if (c.iterations <= 3)
          ds = std::min(o_.ds_max, ds * 1.5);
        else if (c.iterations >= 6)
          ds = std::max(o_.ds_min, ds * 0.6);
      }
    }
  }

private:
  Problem& P_;
  Options o_;
  int n_;
  double dir_ = 1.0;
  Branch b_;

  Branch stop(const std::string& why) {
    b_.complete = false;
    b_.message = why;
    return std::move(b_);
  }

  VectorXd join(const Vector& u, double p) const {
    VectorXd x(n_ + 1);
    for (int i = 0; i < n_; ++i) x[i] = u[i];
    x[n_] = p;
    return x;
  }
  static Vector to_vec(const VectorXd& v) { return Vector(v.data(), v.data() + v.size()); }

  Evaluation eval(const VectorXd& x, Derivatives d) {
    ++b_.stats.evaluations;
    if (d == Derivatives::all) ++b_.stats.parameter_columns;
    Evaluation e = P_.evaluate(to_vec(x.head(n_)), x[n_], d);
    if (e.ok &&
        (static_cast<int>(e.residual.size()) != n_ ||
         (d != Derivatives::none && static_cast<int>(e.jacobian.size()) != n_ * (n_ + 1)))) {
      e.ok = false;
      e.message = "the problem returned the wrong number of components";
    }
    return e;
  }

  // Newton on {G(x) = 0, c . (x - anchor) = 0}; G_u at every iterate, G_p at the first only
  // (it changes slowly along the branch and costs two evaluations of G by differences).
  Corrected correct(VectorXd x, const VectorXd& c, const VectorXd& anchor) {
    Corrected r;
    double last_step = std::numeric_limits<double>::infinity();
    VectorXd Gp;
    for (int it = 0;; ++it) {
      const Evaluation e = eval(x, it == 0 ? Derivatives::all : Derivatives::state);
      if (!e.ok) {
        r.why = e.message;
        return r;
      }
      const VectorXd G = Eigen::Map<const VectorXd>(e.residual.data(), n_);
      MatrixXd J =
          Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
              e.jacobian.data(), n_, n_ + 1);
      if (it == 0)
        Gp = J.col(n_);
      else
        J.col(n_) = Gp;
      const double res = G.norm();
      const double plane = c.dot(x - anchor);
      if (!std::isfinite(res)) {
        r.why = "the residual is not finite";
        return r;
      }
      if (res <= P_.residual_tolerance(to_vec(x.head(n_)), x[n_]) &&
          std::abs(plane) <= 1e-12 * (1.0 + x.norm())) {
        r.ok = true;
        r.x = x;
        r.J = J;
        r.iterations = it;
        return r;
      }
      if (it >= o_.max_corrector_iterations) {
        r.why = "no convergence in " + std::to_string(it) +
                " corrector iterations (|G| = " + num(res) + ")";
        return r;
      }
      MatrixXd A(n_ + 1, n_ + 1);
      A.topRows(n_) = J;
      A.row(n_) = c.transpose();
      VectorXd rhs(n_ + 1);
      rhs.head(n_) = -G;
      rhs[n_] = -plane;
      const VectorXd dx = A.colPivHouseholderQr().solve(rhs);
      if (!dx.allFinite()) {
        r.why = "the corrector's linear system is singular";
        return r;
      }
      const double step = dx.norm();
      if (it >= 2 && step > 2.0 * last_step) {
        r.why = "the corrector diverges (|dx| " + num(step) + " after " + num(last_step) + ")";
        return r;
      }
      last_step = step;
      x += dx;
    }
  }

  // The corrector at a fixed parameter: c = e_p.
  Corrected fixed(VectorXd x, double p) {
    x[n_] = p;
    VectorXd c = VectorXd::Zero(n_ + 1);
    c[n_] = 1.0;
    Corrected r = correct(x, c, x);
    if (!r.ok) {
      std::string why;
      const auto u = P_.solve_at(p, to_vec(x.head(n_)), why);
      ++b_.stats.fallbacks;
      if (!u) {
        r.why += "; the solver at fixed p: " + why;
        return r;
      }
      const std::string first = r.why;
      r = correct(join(*u, p), c, join(*u, p));
      if (!r.ok) r.why = first + "; after the solver at fixed p: " + r.why;
    }
    return r;
  }

  // The unit tangent: [J; t_ref^T] t = [0; 1], normalised (t . t_ref > 0).
  VectorXd tangent(const MatrixXd& J, const VectorXd& t_ref) const {
    MatrixXd A(n_ + 1, n_ + 1);
    A.topRows(n_) = J;
    A.row(n_) = t_ref.transpose();
    VectorXd rhs = VectorXd::Zero(n_ + 1);
    rhs[n_] = 1.0;
    VectorXd t = A.colPivHouseholderQr().solve(rhs);
    if (!t.allFinite() || t.norm() == 0.0) return t_ref;
    return t / t.norm();
  }

  double augmented_det(const MatrixXd& J, const VectorXd& t) const {
    MatrixXd A(n_ + 1, n_ + 1);
    A.topRows(n_) = J;
    A.row(n_) = t.transpose();
    return A.determinant();
  }

  BranchPoint make_point(const Corrected& c, const VectorXd& t_ref, double sigma) {
    BranchPoint p;
    p.u = to_vec(c.x.head(n_));
    p.p = c.x[n_];
    const VectorXd t = tangent(c.J, t_ref);
    p.tangent = to_vec(t);
    p.det = augmented_det(c.J, t);
    p.sigma = sigma;
    p.corrector_iterations = c.iterations;
    ++b_.stats.observations;
    p.observation = P_.observe(p.u, p.p);
    return p;
  }

  // The special points between points[k] and next.
  void specials(std::size_t k, const BranchPoint& next) {
    const BranchPoint& a = b_.points[k];
    std::vector<SpecialPoint> found;
    if (a.observation.label != next.observation.label)
      found.push_back(refine(SpecialKind::label, -1, k, a, next));
    const std::size_t nt = std::min(a.observation.tests.size(), next.observation.tests.size());
    for (std::size_t i = 0; i < nt; ++i) {
      const double ta = a.observation.tests[i], tb = next.observation.tests[i];
      if (std::isfinite(ta) && std::isfinite(tb) && sign(ta) * sign(tb) < 0.0)
        found.push_back(refine(SpecialKind::test, static_cast<int>(i), k, a, next));
    }
    if (sign(a.tangent[n_]) * sign(next.tangent[n_]) < 0.0)
      found.push_back(refine(SpecialKind::fold, -1, k, a, next));
    if (sign(a.det) * sign(next.det) < 0.0)
      found.push_back(refine(SpecialKind::branch, -1, k, a, next));
    std::sort(found.begin(), found.end(),
              [](const SpecialPoint& l, const SpecialPoint& r) { return l.lo.sigma < r.lo.sigma; });
    for (auto& s : found) b_.special.push_back(std::move(s));
  }

  // Which side of the special point a point is on: true for a's side.
  static bool same_side(SpecialKind kind, int test, int n, const BranchPoint& a,
                        const BranchPoint& m) {
    switch (kind) {
    case SpecialKind::label:
      return m.observation.label == a.observation.label;
    case SpecialKind::test:
      return sign(m.observation.tests[test]) == sign(a.observation.tests[test]);
    case SpecialKind::fold:
      return sign(m.tangent[n]) == sign(a.tangent[n]);
    case SpecialKind::branch:
      return sign(m.det) == sign(a.det);
    }
    return true;
  }

  // The fold's parameter from dp/dsigma linear along the chord: p* = p_lo + t_lo sigma*/2.
  double fold_estimate(const BranchPoint& lo, const BranchPoint& hi) const {
    const double tl = lo.tangent[n_], th = hi.tangent[n_];
    double L = 0.0;
    for (int i = 0; i < n_; ++i) L += (hi.u[i] - lo.u[i]) * (hi.u[i] - lo.u[i]);
    L = std::sqrt(L + (hi.p - lo.p) * (hi.p - lo.p));
    if (!(tl != th)) return 0.5 * (lo.p + hi.p);
    const double s = tl * L / (tl - th);
    return lo.p + 0.5 * tl * s;
  }

  SpecialPoint refine(SpecialKind kind, int test, std::size_t k, const BranchPoint& a,
                      const BranchPoint& b) {
    SpecialPoint s;
    s.kind = kind;
    s.test = test;
    s.after = k;
    s.lo = a;
    s.hi = b;
    const auto width = [&] {
      if (kind != SpecialKind::fold) return std::abs(s.hi.p - s.lo.p);
      const double f = fold_estimate(s.lo, s.hi);
      return std::max(std::abs(f - s.lo.p), std::abs(f - s.hi.p));
    };
    while (o_.refine && width() > o_.parameter_tolerance && s.bisections < o_.max_bisections) {
      const VectorXd xl = join(s.lo.u, s.lo.p), xh = join(s.hi.u, s.hi.p);
      const VectorXd chord = xh - xl;
      if (chord.norm() == 0.0) break;
      const VectorXd c = chord / chord.norm();
      const VectorXd mid = 0.5 * (xl + xh);
      ++s.bisections;
      Corrected cm = correct(mid, c, mid);
      if (!cm.ok && kind != SpecialKind::fold && kind != SpecialKind::branch)
        cm = fixed(mid, mid[n_]);
      if (!cm.ok) {
        s.resolved = false;
        s.message = "the bisection stopped at p = " + num(mid[n_]) + ": " + cm.why;
        break;
      }
      const VectorXd tl = Eigen::Map<const VectorXd>(s.lo.tangent.data(), n_ + 1);
      BranchPoint m;
      m.u = to_vec(cm.x.head(n_));
      m.p = cm.x[n_];
      const VectorXd tm = tangent(cm.J, tl);
      m.tangent = to_vec(tm);
      m.det = augmented_det(cm.J, tm);
      m.sigma = s.lo.sigma + (cm.x - xl).norm();
      m.corrector_iterations = cm.iterations;
      if (kind == SpecialKind::label || kind == SpecialKind::test) {
        ++b_.stats.observations;
        m.observation = P_.observe(m.u, m.p);
        if (!m.observation.ok ||
            (kind == SpecialKind::test && static_cast<int>(m.observation.tests.size()) <= test)) {
          s.resolved = false;
          s.message = "the bisection stopped at p = " + num(m.p) + ": " + m.observation.message;
          break;
        }
      }
      if (same_side(kind, test, n_, s.lo, m))
        s.lo = std::move(m);
      else
        s.hi = std::move(m);
    }
    s.p = kind == SpecialKind::fold ? fold_estimate(s.lo, s.hi) : 0.5 * (s.lo.p + s.hi.p);
    s.bracket = width();
    if (s.resolved && s.bracket > o_.parameter_tolerance && o_.refine) {
      s.resolved = false;
      s.message = "the bracket is still " + num(s.bracket) + " after " +
                  std::to_string(s.bisections) + " bisections";
    }
    return s;
  }
};

} // namespace

Branch continue_branch(Problem& problem, const Vector& u0, const Options& options) {
  return Continuer(problem, options).run(u0);
}

} // namespace coulomb2d::continuation
