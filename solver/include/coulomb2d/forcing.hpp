#pragma once
// The external forcing of one axis, F(t) (dimensionless Eq. 8 -> Eqs. 10-12).
#include <optional>
#include <vector>

#include "coulomb2d/vec2.hpp"

namespace coulomb2d {

/// One harmonic term beta cos(Omega t + phi).
struct Harmonic {
  double beta = 0.0;
  double Omega = 0.0;
  double phi = 0.0;
};

/// The forcing of one axis: a sum of harmonic terms. No term (or only beta = 0 terms) means the
/// axis is unforced. Solvers use only value(), rate() and the bounds, so other kinds of forcing
/// (time series) can be added behind the same interface.
class AxisForcing {
public:
  AxisForcing() = default;
  explicit AxisForcing(std::vector<Harmonic> harmonics) : harmonics_(std::move(harmonics)) {}
  static AxisForcing harmonic(double beta, double Omega, double phi) {
    return AxisForcing({Harmonic{beta, Omega, phi}});
  }

  double value(double t) const; ///< F(t)
  double rate(double t) const;  ///< dF/dt
  double operator()(double t) const { return value(t); }
  bool unforced() const;          ///< F(t) == 0 for all t
  double amplitude_bound() const; ///< sum of |beta|, an upper bound of |F|
  double max_frequency() const;   ///< largest Omega of a forced term (0 when unforced)
  /// Frequencies Omega of the forced terms (beta != 0).
  std::vector<double> frequencies() const;
  const std::vector<Harmonic>& harmonics() const { return harmonics_; }

private:
  std::vector<Harmonic> harmonics_;
};

/// Both axes: F(t) = (F_x(t), F_y(t)).
struct Forcing {
  AxisForcing x;
  AxisForcing y;
  Vec2 value(double t) const { return {x.value(t), y.value(t)}; }
  Vec2 rate(double t) const { return {x.rate(t), y.rate(t)}; }
  double max_frequency() const;
};

/// The common period T = 2 pi / gcd(Omega_1, Omega_2, ...) of the given frequencies, where one
/// exists with T no longer than `max_cycles` times the longest single period 2 pi / min(Omega)
/// (Omega_x = 0.3, Omega_y = 0.2 gives 20 pi: 3 and 2 cycles). Frequencies are compared to a
/// relative tolerance of 1e-12. An empty list (no forcing) has no period: nullopt.
std::optional<double> common_period(const std::vector<double>& Omegas, int max_cycles = 1000);

} // namespace coulomb2d
