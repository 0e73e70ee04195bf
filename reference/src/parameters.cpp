// Admissible oscillator parameters.
#include "coulomb2d/reference/parameters.hpp"

#include <cmath>

namespace coulomb2d::reference {

std::string validate(const OscillatorParameters& p) {
  const auto bad = [](double v) { return !std::isfinite(v); };
  if (bad(p.beta) || p.beta < 0.0) return "beta must be a finite number >= 0";
  if (bad(p.Omega) || p.Omega <= 0.0) return "Omega must be a finite number > 0";
  if (bad(p.xi) || p.xi < 0.0) return "xi must be a finite number >= 0";
  if (bad(p.mu_k) || p.mu_k < 0.0) return "mu_k must be a finite number >= 0";
  if (bad(p.mu_s) || p.mu_s < p.mu_k) return "mu_s must be a finite number >= mu_k";
  return {};
}

} // namespace coulomb2d::reference
