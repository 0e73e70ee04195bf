#pragma once
// The forcing of the independent reference: per axis a sum of harmonic terms
// beta cos(Omega t + phi) (Eqs. 10-11), its derivatives and bounds, evaluated here (not by the
// solver's Forcing), and its change from a base time t0 by angle addition, so that
// F(t0 + tau) - F(t0) keeps full relative precision for small tau at any t0.
#include <array>
#include <vector>

#include "coulomb2d/scene.hpp"

namespace coulomb2d::independent::detail {

struct Term {
  double beta, Omega, phi;
};

class HarmonicForcing {
public:
  /// Copies the terms of both axes (AxisForcing::harmonics(): plain data).
  explicit HarmonicForcing(const Forcing&);
  /// F(t), F'(t), F''(t) of both axes.
  std::array<double, 2> value(double t) const { return sum(t, 0); }
  std::array<double, 2> rate(double t) const { return sum(t, 1); }
  std::array<double, 2> curvature(double t) const { return sum(t, 2); }
  /// Bounds of |F|, |F'|, |F''| (Euclidean, from sum |beta| Omega^k per axis).
  double bound(int derivative) const { return bound_[derivative]; }
  /// The largest Omega (0 when unforced).
  double max_frequency() const { return max_Omega_; }

  /// The forcing seen from a base time t0: with A = Omega t0 + phi and b = Omega tau,
  ///   F(t0 + tau) - F(t0) = beta (-2 sin^2(b/2) cos A - sin b sin A),
  ///   F'(t0 + tau) = -beta Omega (sin A cos b + cos A sin b).
  class Based {
  public:
    Based() = default;
    Based(const HarmonicForcing&, double t0);
    std::array<double, 2> base_value() const { return F0_; }
    std::array<double, 2> change(double tau) const;
    std::array<double, 2> rate(double tau) const;

  private:
    struct Phase {
      double beta, Omega, cA, sA;
    };
    std::array<std::vector<Phase>, 2> terms_;
    std::array<double, 2> F0_{};
  };

private:
  std::array<double, 2> sum(double t, int derivative) const;
  std::array<std::vector<Term>, 2> terms_;
  std::array<double, 3> bound_{};
  double max_Omega_ = 0.0;
};

} // namespace coulomb2d::independent::detail
