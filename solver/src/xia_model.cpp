// Xia's model, Eqs. (13)-(30), in the readings named in xia_model.hpp.
#include "coulomb2d/xia_model.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace coulomb2d {

double friction_direction_angle_as_printed(double a, double b) {
  // Eqs. (6)/(13) verbatim. The printed first branch needs b != 0; we let it cover b == 0 too
  // (a >= 0, b = 0 gives 0), otherwise the printed cases leave (a >= 0, b = 0) undefined.
  if (a >= 0.0) return std::atan(b / a);
  if (b >= 0.0) return std::numbers::pi - std::atan(b / a); // erratum: should be pi + atan
  return std::numbers::pi + std::atan(b / a);
}

double direction_angle(double a, double b) {
  return std::atan2(b, a);
}

std::optional<double> friction_direction_angle(Vec2 v, Vec2 F_in) {
  // Eq. (14), reading of docs/physics.md, errata 4: "x' v y' != 0" means (x', y') != (0, 0).
  if (v.x != 0.0 || v.y != 0.0) return direction_angle(v.x, v.y);             // chi, Eq. (6)
  if (F_in.x != 0.0 || F_in.y != 0.0) return direction_angle(F_in.x, F_in.y); // psi, Eq. (13)
  return std::nullopt; // the empty set: zero friction force equilibrium
}

double sech(double eta) {
  // Eq. (24). 1/cosh overflows to 1/inf = 0 for |eta| > ~710: the right limit, never NaN.
  return 1.0 / std::cosh(eta);
}

namespace {

Vec2 unit(std::optional<double> theta) {
  // R(theta) of Eq. (18): the unit vector along theta, or zero when theta is undetermined.
  if (!theta) return {0.0, 0.0};
  return {std::cos(*theta), std::sin(*theta)};
}

Vec2 weights(const XiaParameters& p, Vec2 v) {
  if (p.isotropic) {
    const double w = sech(p.alpha * norm(v));
    return {w, w};
  }
  return {sech(p.alpha * v.x), sech(p.alpha * v.y)}; // Eqs. (25)-(26): per component
}

Vec2 stick_resultant(const XiaParameters& p, Vec2 F_in, Vec2 e) {
  const double mu_s = p.system.mu_s;
  if (p.stick_resultant == StickResultant::literal) {
    // Eqs. (21)-(22) with F_mu_s = R(theta) N mu_s (cos theta, sin theta) of Eq. (17).
    return F_in - mu_s * e;
  }
  // Consistent reading (docs/physics.md, errata 5): static friction balances the input force up to
  // mu_s (Eq. 16), and at the limit is mu_s along F_in (Eq. 17 with theta from Eq. 13).
  const double m = norm(F_in);
  if (m <= mu_s) return {0.0, 0.0};
  return F_in * (1.0 - mu_s / m);
}

} // namespace

bool breakaway_condition(const System& sys, Vec2 F_in) {
  return norm(F_in) > sys.mu_s; // Eq. (29)
}

bool stick_condition_eq30(const XiaParameters& p, Vec2 F_in, Vec2 v, std::optional<double> theta) {
  // Eq. (30) as printed, with the model's own weights. With theta undetermined R(theta) = 0 and
  // the strict inequalities fail. Note (docs/physics.md, errata 7, and our finding): for motion
  // along an axis the other component reads |0| < |0|, so Eq. (30) never declares stick on a 1-D
  // line.
  const Vec2 e = unit(theta);
  const Vec2 w = weights(p, v);
  const double mu_s = p.system.mu_s, mu_k = p.system.mu_k;
  const double lim_x = std::abs(mu_s * e.x * w.x + mu_k * e.x * (1.0 - w.x));
  const double lim_y = std::abs(mu_s * e.y * w.y + mu_k * e.y * (1.0 - w.y));
  return std::abs(F_in.x) < lim_x && std::abs(F_in.y) < lim_y;
}

XiaForces xia_forces(const XiaParameters& p, Vec2 F, Vec2 q, Vec2 v) {
  XiaForces f;
  f.F_in = input_force(p.system, F, q, v);
  f.theta = friction_direction_angle(v, f.F_in);
  const Vec2 e = unit(f.theta);
  f.F_h = f.F_in - p.system.mu_k * e; // Eqs. (15), (19)-(20): kinetic friction along theta
  f.F_l = stick_resultant(p, f.F_in, e);
  f.weight = weights(p, v);
  // Eqs. (25)-(26).
  f.F_r = {f.F_l.x * f.weight.x + f.F_h.x * (1.0 - f.weight.x),
           f.F_l.y * f.weight.y + f.F_h.y * (1.0 - f.weight.y)};
  f.friction = f.F_in - f.F_r; // Eq. (27) with Eqs. (10)-(11): x'' = F_in - F_mu
  f.stuck_branch = v.x == 0.0 && v.y == 0.0 && norm(f.F_in) < p.system.mu_s; // Eq. (16)
  f.stick_eq30 = stick_condition_eq30(p, f.F_in, v, f.theta);
  return f;
}

XiaJacobian xia_jacobian(const XiaParameters& p, Vec2 F, Vec2 q, Vec2 v) {
  const XiaForces f = xia_forces(p, F, q, v);
  const double mu_s = p.system.mu_s, mu_k = p.system.mu_k;
  const bool moving = v.x != 0.0 || v.y != 0.0;
  const Vec2 e = unit(f.theta);
  // de/dv and de/dF_in: e = v/|v| while moving, F_in/|F_in| at rest (Eq. 14).
  double de_dv[2][2] = {{0, 0}, {0, 0}}, de_dF[2][2] = {{0, 0}, {0, 0}};
  const double ev[2] = {e.x, e.y};
  if (f.theta) {
    const double r = moving ? norm(v) : norm(f.F_in);
    auto& de = moving ? de_dv : de_dF;
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) de[i][j] = ((i == j ? 1.0 : 0.0) - ev[i] * ev[j]) / r;
  }
  double dFh_dF[2][2], dFh_dv[2][2], dFl_dF[2][2], dFl_dv[2][2];
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      const double I = i == j ? 1.0 : 0.0;
      dFh_dF[i][j] = I - mu_k * de_dF[i][j];
      dFh_dv[i][j] = -mu_k * de_dv[i][j];
      if (p.stick_resultant == StickResultant::literal) {
        dFl_dF[i][j] = I - mu_s * de_dF[i][j];
        dFl_dv[i][j] = -mu_s * de_dv[i][j];
      } else {
        const double m = norm(f.F_in);
        const double u[2] = {f.F_in.x / m, f.F_in.y / m};
        dFl_dF[i][j] = m <= mu_s ? 0.0 : I - mu_s * (I - u[i] * u[j]) / m;
        dFl_dv[i][j] = 0.0;
      }
    }
  // dw_i/dv_j.
  double dw_dv[2][2] = {{0, 0}, {0, 0}};
  const double vv[2] = {v.x, v.y};
  if (p.isotropic) {
    const double s = norm(v);
    if (s > 0.0) {
      const double g = -p.alpha * sech(p.alpha * s) * std::tanh(p.alpha * s);
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) dw_dv[i][j] = g * vv[j] / s;
    }
  } else {
    for (int i = 0; i < 2; ++i)
      dw_dv[i][i] = -p.alpha * sech(p.alpha * vv[i]) * std::tanh(p.alpha * vv[i]);
  }
  const double w[2] = {f.weight.x, f.weight.y};
  const double Fl[2] = {f.F_l.x, f.F_l.y}, Fh[2] = {f.F_h.x, f.F_h.y};
  XiaJacobian J{};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      J.dFr_dFin[i][j] = dFl_dF[i][j] * w[i] + dFh_dF[i][j] * (1.0 - w[i]);
      // (1 - w) ~ alpha^2 v^2 / 2 tames the 1/|v| of de/dv near v = 0; at v == 0 exactly the
      // kinetic part is weighted by 0, so its (undefined) derivative does not enter.
      const double kinetic = 1.0 - w[i] == 0.0 ? 0.0 : dFh_dv[i][j] * (1.0 - w[i]);
      J.dFr_dv[i][j] = dFl_dv[i][j] * w[i] + kinetic + (Fl[i] - Fh[i]) * dw_dv[i][j];
    }
  return J;
}

XiaSystem::XiaSystem(const Scene& scene)
    : p_{scene.system, scene.run.alpha, scene.run.model == Model::xia_isotropic,
         scene.run.stick_resultant},
      forcing_(scene.forcing) {}

XiaForces XiaSystem::forces(double t, const State& s) const {
  return xia_forces(p_, forcing_.value(t), position(s), velocity(s));
}

void XiaSystem::operator()(const State& s, State& dsdt, double t) const {
  const Vec2 a = forces(t, s).F_r; // Eq. (27), m = 1
  dsdt = {s[ivx], s[ivy], a.x, a.y};
}

void XiaSystem::jacobian(const State& s, double t, double J[4][4], double dfdt[4]) const {
  const XiaJacobian d = xia_jacobian(p_, forcing_.value(t), position(s), velocity(s));
  const double xi[2] = {p_.system.xi_x, p_.system.xi_y};
  const Vec2 dF = forcing_.rate(t);
  const double dFv[2] = {dF.x, dF.y};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) J[r][c] = 0.0;
  J[0][2] = 1.0;
  J[1][3] = 1.0;
  dfdt[0] = dfdt[1] = 0.0;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      J[2 + i][j] = -d.dFr_dFin[i][j];                              // dF_in/dq = -I
      J[2 + i][2 + j] = -d.dFr_dFin[i][j] * xi[j] + d.dFr_dv[i][j]; // dF_in/dv = -xi
    }
    dfdt[2 + i] = d.dFr_dFin[i][0] * dFv[0] + d.dFr_dFin[i][1] * dFv[1]; // dF_in/dt = F'(t)
  }
}

} // namespace coulomb2d
