#pragma once
// One slide of the exact law in the Sundman time sigma (dt = |v| dsigma), with the velocity in
// polar form v = exp(l) (cos theta, sin theta), relative to the slide's base point (t0, q0): the
// state u = (tau, dx, dy, l, theta) with t = t0 + tau, q = q0 + (dx, dy) obeys
//   dtau/dsigma = s, dx/dsigma = s^2 cos theta, dy/dsigma = s^2 sin theta,
//   dl/dsigma = F_in.e - mu_k, dtheta/dsigma = F_in.e_perp,   s = exp(l),
// with F_in = F(t) - q - Xi v (Eq. 23) and the kinetic friction mu_k e opposing v (Eqs. 10-11).
// F_in = F_in0 + D, F_in0 = F(t0) - q0 = m0 (cos theta0, sin theta0), D = F(t0 + tau) - F(t0) -
// (dx, dy) - Xi v, and
//   F_in.e - mu_k = (m0 - mu_k) - 2 m0 sin^2((theta - theta0)/2) + D.e,
//   F_in.e_perp = m0 sin(theta0 - theta) + D.e_perp,
// so that the speed's rate keeps full precision where it is small (a slow start after a
// breakaway at |F_in| = mu_k, where it grows from 0 like a tau): no absolute time enters it.
// Integrated with GSL's implicit Bulirsch-Stoer stepper (bsimp, Bader-Deuflhard, with the
// Jacobian below): the direction's relaxation towards F_in (rate |F_in| in sigma) is stiff over
// the long sigma spans of a slow start after a breakaway at |F_in| = mu_k; an explicit stepper
// would be held to steps of ~5/|F_in| there.
#include <array>
#include <cstdint>
#include <string>

#include "harmonic_forcing.hpp"

struct gsl_odeiv2_step_struct;
struct gsl_odeiv2_control_struct;
struct gsl_odeiv2_evolve_struct;

namespace coulomb2d::independent::detail {

using SlideState = std::array<double, 5>; // tau, dx, dy, l = ln|v|, theta
inline constexpr int it = 0, ix = 1, iy = 2, il = 3, ith = 4;

struct SlideSystem {
  SlideSystem(const HarmonicForcing* F, const System& sys)
      : forcing(F), xi_x(sys.xi_x), xi_y(sys.xi_y), mu_k(sys.mu_k) {}
  const HarmonicForcing* forcing;
  double xi_x, xi_y, mu_k;
  std::int64_t calls = 0;
  /// The base point of the slide: t0, q0, and F_in0 = F(t0) - q0 = m0 (cos theta0, sin theta0).
  void set_base(double t0, double qx, double qy);
  double t0 = 0.0, qx0 = 0.0, qy0 = 0.0, m0 = 0.0, theta0 = 0.0;
  std::array<double, 2> Fin0{};
  HarmonicForcing::Based based;
  /// du/dsigma
  void rhs(const SlideState& u, SlideState& du);
  /// d(du/dsigma)/du, row major
  void jacobian(const SlideState& u, double J[25]);
  /// F_in at the state
  std::array<double, 2> F_in_at(const SlideState& u) const;
  double time(const SlideState& u) const { return t0 + u[it]; }
  double x(const SlideState& u) const { return qx0 + u[ix]; }
  double y(const SlideState& u) const { return qy0 + u[iy]; }
};

/// The stepper: one accepted step at a time, and re-integrations of the last step (GSL has no
/// dense output) to locate output times, extremes and the end of the run inside it.
class SlideIntegrator {
public:
  /// tol: local error tolerance, absolute on t, l, theta and on x, y scaled by position_scale.
  SlideIntegrator(SlideSystem&, double tol, double position_scale);
  ~SlideIntegrator();
  SlideIntegrator(const SlideIntegrator&) = delete;
  SlideIntegrator& operator=(const SlideIntegrator&) = delete;

  /// A new slide from u with the first trial step h (in sigma).
  void start(const SlideState& u, double h);
  /// One accepted step. Steps turning theta by more than 0.5 rad are rejected and halved, so
  /// that x' and y' change sign at most once within a step, and so are steps changing the speed
  /// by more than a factor e^2.5 ~ 12, so that the direction's deviation from a straight approach
  /// (which grows at most like 1/s) is seen at every decade of the speed. false on a GSL failure
  /// or a non-finite state (message()).
  bool step();
  const SlideState& previous() const { return prev_; }
  const SlideState& current() const { return cur_; }
  double last_step() const { return H_; }
  /// The state a single step of length d in [0, last_step()] from previous() reaches.
  SlideState at(double d) const;
  /// The d in [0, last_step()] where g(at(d)) = 0, by Illinois regula falsi on re-integrated
  /// single steps, given g(previous()) and g(current()) of opposite signs (or zero); `value` is
  /// set to at(d). Converges to |g| <= g_tol or an interval of adjacent doubles.
  template <class G> double locate(G&& g, double g_tol, SlideState& value) const {
    double a = 0.0, b = H_;
    double fa = g(prev_), fb = g(cur_);
    if (fa == 0.0) {
      value = prev_;
      return 0.0;
    }
    value = cur_;
    if (fb == 0.0) return b;
    int side = 0;
    for (int k = 0; k < 200; ++k) {
      double c = b - fb * (b - a) / (fb - fa);
      if (!(c > std::min(a, b) && c < std::max(a, b))) c = 0.5 * (a + b);
      const SlideState uc = at(c);
      const double fc = g(uc);
      if ((fc > 0.0) == (fb > 0.0)) { // c replaces b; a stays: halve f(a) when it stays twice
        if (side == -1) fa *= 0.5;
        side = -1;
      } else {
        a = b;
        fa = fb;
        side = +1;
      }
      b = c;
      fb = fc;
      value = uc;
      if (std::abs(fc) <= g_tol || std::abs(b - a) <= 2.0 * 2.2e-16 * std::abs(b)) break;
    }
    return b;
  }
  std::int64_t steps() const { return steps_; }
  std::int64_t rejected() const;
  const std::string& message() const { return message_; }

private:
  SlideSystem& sys_;
  void* gsl_sys_;
  gsl_odeiv2_step_struct* stepper_;
  gsl_odeiv2_step_struct* single_;
  gsl_odeiv2_control_struct* control_;
  gsl_odeiv2_evolve_struct* evolve_;
  double sigma_ = 0.0, h_ = 0.0, H_ = 0.0;
  SlideState prev_{}, cur_{};
  std::int64_t steps_ = 0, rejected_ = 0, failed_ = 0;
  void reset();
  std::string message_;
};

} // namespace coulomb2d::independent::detail
