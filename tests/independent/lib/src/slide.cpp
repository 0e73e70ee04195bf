#include "slide.hpp"

#include <algorithm>
#include <cmath>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

namespace coulomb2d::independent::detail {

void SlideSystem::set_base(double t, double qx, double qy) {
  t0 = t;
  qx0 = qx;
  qy0 = qy;
  based = HarmonicForcing::Based(*forcing, t);
  const auto F = based.base_value();
  Fin0 = {F[0] - qx, F[1] - qy};
  m0 = std::hypot(Fin0[0], Fin0[1]);
  theta0 = m0 > 0.0 ? std::atan2(Fin0[1], Fin0[0]) : 0.0;
}

std::array<double, 2> SlideSystem::F_in_at(const SlideState& u) const {
  const double s = std::exp(u[il]);
  const auto dF = based.change(u[it]);
  return {Fin0[0] + dF[0] - u[ix] - xi_x * s * std::cos(u[ith]),
          Fin0[1] + dF[1] - u[iy] - xi_y * s * std::sin(u[ith])};
}

void SlideSystem::rhs(const SlideState& u, SlideState& du) {
  ++calls;
  const double s = std::exp(u[il]), c = std::cos(u[ith]), n = std::sin(u[ith]);
  const auto dF = based.change(u[it]);
  // D = F_in - F_in0 (Eq. 23 relative to the base point)
  const double Dx = dF[0] - u[ix] - xi_x * s * c, Dy = dF[1] - u[iy] - xi_y * s * n;
  const double half = std::sin(0.5 * (u[ith] - theta0));
  du[it] = s;
  du[ix] = s * s * c;
  du[iy] = s * s * n;
  du[il] = (m0 - mu_k) - 2.0 * m0 * half * half + (Dx * c + Dy * n);
  du[ith] = m0 * std::sin(theta0 - u[ith]) + (-Dx * n + Dy * c);
}

void SlideSystem::jacobian(const SlideState& u, double J[25]) {
  const double s = std::exp(u[il]), c = std::cos(u[ith]), n = std::sin(u[ith]);
  const auto Fin = F_in_at(u);
  const auto dF = based.rate(u[it]);
  const double fx = Fin[0], fy = Fin[1];
  // d(fx)/d(tau, dx, dy, l, theta) = (F_x', -1, 0, -xi_x s c, xi_x s n), likewise fy
  std::fill(J, J + 25, 0.0);
  J[0 * 5 + il] = s;
  J[1 * 5 + il] = 2.0 * s * s * c;
  J[1 * 5 + ith] = -s * s * n;
  J[2 * 5 + il] = 2.0 * s * s * n;
  J[2 * 5 + ith] = s * s * c;
  double* r = J + 3 * 5; // fx c + fy n - mu_k
  r[it] = dF[0] * c + dF[1] * n;
  r[ix] = -c;
  r[iy] = -n;
  r[il] = -xi_x * s * c * c - xi_y * s * n * n;
  r[ith] = xi_x * s * n * c - fx * n - xi_y * s * c * n + fy * c;
  r = J + 4 * 5; // -fx n + fy c
  r[it] = -dF[0] * n + dF[1] * c;
  r[ix] = n;
  r[iy] = -c;
  r[il] = xi_x * s * c * n - xi_y * s * n * c;
  r[ith] = -xi_x * s * n * n - fx * c - xi_y * s * c * c - fy * n;
}

namespace {

int gsl_rhs(double, const double y[], double dydt[], void* p) {
  SlideState u, du;
  std::copy(y, y + 5, u.begin());
  static_cast<SlideSystem*>(p)->rhs(u, du);
  std::copy(du.begin(), du.end(), dydt);
  return GSL_SUCCESS;
}

int gsl_jac(double, const double y[], double* dfdy, double dfdt[], void* p) {
  SlideState u;
  std::copy(y, y + 5, u.begin());
  static_cast<SlideSystem*>(p)->jacobian(u, dfdy);
  std::fill(dfdt, dfdt + 5, 0.0); // autonomous in sigma
  return GSL_SUCCESS;
}

bool finite(const SlideState& u) {
  return std::all_of(u.begin(), u.end(), [](double a) { return std::isfinite(a); });
}

} // namespace

SlideIntegrator::SlideIntegrator(SlideSystem& sys, double tol, double position_scale) : sys_(sys) {
  auto* g = new gsl_odeiv2_system{gsl_rhs, gsl_jac, 5, &sys_};
  gsl_sys_ = g;
  const gsl_odeiv2_step_type* type = gsl_odeiv2_step_bsimp;
  stepper_ = gsl_odeiv2_step_alloc(type, 5);
  single_ = gsl_odeiv2_step_alloc(type, 5);
  // absolute tolerances: t, x, y (scaled), l (relative speed), theta
  const double scale[5] = {1.0, position_scale, position_scale, 1.0, 1.0};
  control_ = gsl_odeiv2_control_scaled_new(tol, 0.0, 0.0, 0.0, scale, 5);
  evolve_ = gsl_odeiv2_evolve_alloc(5);
}

SlideIntegrator::~SlideIntegrator() {
  gsl_odeiv2_evolve_free(evolve_);
  gsl_odeiv2_control_free(control_);
  gsl_odeiv2_step_free(single_);
  gsl_odeiv2_step_free(stepper_);
  delete static_cast<gsl_odeiv2_system*>(gsl_sys_);
}

std::int64_t SlideIntegrator::rejected() const {
  return rejected_ + failed_ + static_cast<std::int64_t>(evolve_->failed_steps);
}

void SlideIntegrator::reset() {
  failed_ += static_cast<std::int64_t>(evolve_->failed_steps);
  gsl_odeiv2_evolve_reset(evolve_);
  gsl_odeiv2_step_reset(stepper_);
}

void SlideIntegrator::start(const SlideState& u, double h) {
  reset();
  sigma_ = 0.0;
  h_ = h;
  prev_ = cur_ = u;
  H_ = 0.0;
}

bool SlideIntegrator::step() {
  auto* g = static_cast<gsl_odeiv2_system*>(gsl_sys_);
  for (int attempt = 0; attempt < 10000; ++attempt) {
    double sigma = sigma_, h = h_;
    SlideState y = cur_;
    const int status = gsl_odeiv2_evolve_apply(evolve_, control_, stepper_, g, &sigma,
                                               sigma_ + 1e300, &h, y.data());
    if (status != GSL_SUCCESS) {
      message_ = std::string("GSL evolve: ") + gsl_strerror(status);
      return false;
    }
    const double H = sigma - sigma_;
    if (!finite(y) || std::abs(y[ith] - cur_[ith]) > 0.5 || std::abs(y[il] - cur_[il]) > 2.5) {
      ++rejected_;
      if (!(H > 0.0) || H < 1e-300) {
        message_ = "non-finite state or a step underflow in a slide";
        return false;
      }
      h_ = 0.5 * H;
      reset();
      continue;
    }
    ++steps_;
    prev_ = cur_;
    cur_ = y;
    H_ = H;
    sigma_ = sigma;
    h_ = h;
    return true;
  }
  message_ = "10000 rejected steps in a row";
  return false;
}

SlideState SlideIntegrator::at(double d) const {
  if (d <= 0.0) return prev_;
  if (d >= H_) return cur_;
  auto* g = static_cast<gsl_odeiv2_system*>(gsl_sys_);
  SlideState y = prev_;
  double err[5];
  gsl_odeiv2_step_reset(single_);
  gsl_odeiv2_step_apply(single_, sigma_ - H_, d, y.data(), err, nullptr, nullptr, g);
  return y;
}

} // namespace coulomb2d::independent::detail
