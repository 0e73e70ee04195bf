#pragma once
// Xia's model as printed, Eqs. (13)-(30), with the readings of docs/physics.md chosen and
// named where the paper is ambiguous. Each piece is a free function, tested on its own.
#include <optional>

#include "coulomb2d/input_force.hpp"
#include "coulomb2d/scene.hpp"

namespace coulomb2d {

/// Eqs. (6) and (13) exactly as printed: atan(b/a) for a >= 0, pi - atan(b/a) for a < 0 and
/// b >= 0, pi + atan(b/a) for a < 0 and b < 0. Erratum (docs/physics.md, errata 1): the middle
/// branch is in the wrong quadrant (it should be pi + atan(b/a)); kept only so a test can show it.
double friction_direction_angle_as_printed(double a, double b);
/// The intended angle of Eqs. (6)/(13): atan2(b, a) in (-pi, pi].
double direction_angle(double a, double b);

/// Eq. (14) with the reading of item 4: from the velocity when (x', y') != (0, 0), from the
/// input force when the mass is at rest and F_in != (0, 0), undetermined (nullopt, the empty set
/// of Eq. 14) when both vanish.
std::optional<double> friction_direction_angle(Vec2 velocity, Vec2 F_in);

/// Eq. (24): sech(eta) = 2 / (e^-eta + e^eta); 0 (not NaN) for |eta| beyond overflow.
double sech(double eta);

/// All forces of Xia's model at one state.
struct XiaForces {
  Vec2 F_in;                   ///< Eq. (23)
  std::optional<double> theta; ///< Eq. (14)
  Vec2 F_h;                    ///< slip resultant, Eqs. (19)-(20)
  Vec2 F_l;                    ///< stick resultant, Eqs. (21)-(22), in the chosen reading
  Vec2 weight;                 ///< (sech(alpha x'), sech(alpha y')), or sech(alpha |v|) twice
  Vec2 F_r;                    ///< Eqs. (25)-(26): the acceleration (x'', y''), Eq. (27)
  Vec2 friction;               ///< acting friction F_mu = F_in - F_r
  bool stuck_branch = false;   ///< Eq. (16) selected: v == 0 and |F_in| < mu_s
  bool stick_eq30 = false;     ///< the stick condition of Eq. (30) holds
};

struct XiaParameters {
  System system;
  double alpha = 1000.0;
  bool isotropic = false; ///< weight sech(alpha |v|) instead of per component
  StickResultant stick_resultant = StickResultant::consistent;
};

XiaForces xia_forces(const XiaParameters&, Vec2 forcing, Vec2 position, Vec2 velocity);

/// Eq. (30): the slip -> stick condition, per component, as printed (with the model's weights).
bool stick_condition_eq30(const XiaParameters&, Vec2 F_in, Vec2 velocity,
                          std::optional<double> theta);
/// Eqs. (28)-(29): stick -> slip when |F_in| > mu_s (the isotropic form, Eq. 29; Eq. 28's
/// componentwise form with F_mu_s from Eq. 17 is equivalent for a defined theta).
bool breakaway_condition(const System&, Vec2 F_in);

/// d F_r / d F_in and d F_r / d v (at fixed F_in): the pieces of the analytic Jacobian.
struct XiaJacobian {
  double dFr_dFin[2][2];
  double dFr_dv[2][2];
};
XiaJacobian xia_jacobian(const XiaParameters&, Vec2 forcing, Vec2 position, Vec2 velocity);

/// The odeint system of Eq. (27): d/dt (x, y, x', y') = (x', y', F_rx, F_ry).
class XiaSystem {
public:
  XiaSystem(const Scene& scene);
  void operator()(const State& s, State& dsdt, double t) const;
  XiaForces forces(double t, const State& s) const;
  /// J = d f / d s (4x4, row-major) and df/dt, for the stiff integrator.
  void jacobian(const State& s, double t, double J[4][4], double dfdt[4]) const;
  const XiaParameters& parameters() const { return p_; }

private:
  XiaParameters p_;
  Forcing forcing_;
};

} // namespace coulomb2d
