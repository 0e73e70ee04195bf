#include "harmonic_forcing.hpp"

#include <algorithm>
#include <cmath>

namespace coulomb2d::independent::detail {

HarmonicForcing::HarmonicForcing(const Forcing& forcing) {
  const AxisForcing* axes[2] = {&forcing.x, &forcing.y};
  std::array<std::array<double, 3>, 2> b{};
  for (int i = 0; i < 2; ++i) {
    for (const Harmonic& h : axes[i]->harmonics()) {
      if (h.beta == 0.0) continue;
      terms_[i].push_back({h.beta, h.Omega, h.phi});
      for (int k = 0; k < 3; ++k) b[i][k] += std::abs(h.beta) * std::pow(std::abs(h.Omega), k);
      max_Omega_ = std::max(max_Omega_, std::abs(h.Omega));
    }
  }
  for (int k = 0; k < 3; ++k) bound_[k] = std::hypot(b[0][k], b[1][k]);
}

// d^k/dt^k beta cos(Omega t + phi)
std::array<double, 2> HarmonicForcing::sum(double t, int derivative) const {
  std::array<double, 2> out{0.0, 0.0};
  for (int i = 0; i < 2; ++i)
    for (const Term& h : terms_[i]) {
      const double arg = h.Omega * t + h.phi;
      switch (derivative) {
      case 0:
        out[i] += h.beta * std::cos(arg);
        break;
      case 1:
        out[i] -= h.beta * h.Omega * std::sin(arg);
        break;
      default:
        out[i] -= h.beta * h.Omega * h.Omega * std::cos(arg);
        break;
      }
    }
  return out;
}

HarmonicForcing::Based::Based(const HarmonicForcing& F, double t0) {
  for (int i = 0; i < 2; ++i)
    for (const Term& h : F.terms_[i]) {
      const double A = h.Omega * t0 + h.phi;
      terms_[i].push_back({h.beta, h.Omega, std::cos(A), std::sin(A)});
      F0_[i] += h.beta * std::cos(A);
    }
}

std::array<double, 2> HarmonicForcing::Based::change(double tau) const {
  std::array<double, 2> out{0.0, 0.0};
  for (int i = 0; i < 2; ++i)
    for (const Phase& p : terms_[i]) {
      const double b = p.Omega * tau, sh = std::sin(0.5 * b);
      out[i] += p.beta * (-2.0 * sh * sh * p.cA - std::sin(b) * p.sA);
    }
  return out;
}

std::array<double, 2> HarmonicForcing::Based::rate(double tau) const {
  std::array<double, 2> out{0.0, 0.0};
  for (int i = 0; i < 2; ++i)
    for (const Phase& p : terms_[i]) {
      const double b = p.Omega * tau;
      out[i] -= p.beta * p.Omega * (p.sA * std::cos(b) + p.cA * std::sin(b));
    }
  return out;
}

} // namespace coulomb2d::independent::detail
