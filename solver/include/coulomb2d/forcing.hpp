#pragma once
// The external forcing of one axis, F(t) (dimensionless Eq. 8 -> Eqs. 10-12).
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "coulomb2d/vec2.hpp"

namespace coulomb2d {

/// One harmonic term beta cos(Omega t + phi).
struct Harmonic {
  double beta = 0.0;
  double Omega = 0.0;
  double phi = 0.0;
};

/// A sampled forcing F(t_i) = F_i (a time series), interpolated linearly (default) or with a
/// natural cubic spline. Linear interpolation allows a repeated time, t_i == t_{i+1}: a step of
/// F at t_i (right-continuous). Outside [t_0, t_n] the extension decides: none (the end values
/// hold, and scenes refuse runs the series does not cover), hold, zero, or periodic (period
/// t_n - t_0; at t_0 + k (t_n - t_0) the value is F_0, so F steps there unless F_n = F_0).
class Series {
public:
  enum class Interpolation { linear, cubic };
  enum class Extension { none, hold, zero, periodic };
  /// What is wrong with the samples: the index of the first offending sample (from 0) and why.
  struct Problem {
    std::size_t index;
    std::string why;
  };
  /// Throws std::invalid_argument ("sample N (t = ...): why") on what problem() finds.
  Series(std::vector<double> t, std::vector<double> F, Interpolation interpolation,
         Extension extension = Extension::none);
  /// t must not decrease (increase strictly for cubic), no time three times, at least two
  /// samples spanning some time, every value finite.
  static std::optional<Problem> problem(const std::vector<double>& t, const std::vector<double>& F,
                                        Interpolation interpolation);
  double value(double t) const;
  double rate(double t) const;
  double begin() const { return t_.front(); }
  double end() const { return t_.back(); }
  Interpolation interpolation() const { return interpolation_; }
  Extension extension() const { return extension_; }
  const std::vector<double>& times() const { return t_; }
  const std::vector<double>& values() const { return F_; }
  /// max |F(t)| over the series, exact for both interpolations (and every extension).
  double amplitude_bound() const;
  /// The smallest positive spacing of the sample times.
  double min_spacing() const;
  /// The first sample time strictly after t (of any repeat when periodic); infinity when none.
  double next_breakpoint(double t) const;

private:
  double inside(double t) const; // value on [t_0, t_n]
  double inside_rate(double t) const;
  double wrap(double t) const; // periodic: t moved into [t_0, t_n)
  std::size_t interval(double t) const;
  std::vector<double> t_, F_;
  std::vector<double> M_; // second derivatives of the cubic spline at the knots
  Interpolation interpolation_;
  Extension extension_;
};

std::string_view to_string(Series::Extension);

/// The forcing of one axis: a sum of harmonic terms plus, optionally, a time series. No term
/// (or only beta = 0 terms) and no series means the axis is unforced. Solvers use only value(),
/// rate(), the bounds and the breakpoints, so any kind of forcing fits behind this interface.
class AxisForcing {
public:
  AxisForcing() = default;
  explicit AxisForcing(std::vector<Harmonic> harmonics) : harmonics_(std::move(harmonics)) {
    cache_phase();
  }
  AxisForcing(std::vector<Harmonic> harmonics, std::shared_ptr<const Series> series)
      : harmonics_(std::move(harmonics)), series_(std::move(series)) {
    cache_phase();
  }
  static AxisForcing harmonic(double beta, double Omega, double phi) {
    return AxisForcing({Harmonic{beta, Omega, phi}});
  }

  double value(double t) const; ///< F(t)
  double rate(double t) const;  ///< dF/dt
  double operator()(double t) const { return value(t); }
  bool unforced() const;          ///< F(t) == 0 for all t
  double amplitude_bound() const; ///< an upper bound of |F(t)| (sum of |beta| + series bound)
  /// Largest Omega of a forced term (0 when unforced); a series counts as its Nyquist frequency
  /// pi / (smallest sample spacing), so samplers resolve it.
  double max_frequency() const;
  /// Frequencies Omega of the forced harmonic terms (beta != 0).
  std::vector<double> frequencies() const;
  const std::vector<Harmonic>& harmonics() const { return harmonics_; }
  const Series* series() const { return series_.get(); }
  /// True when F is a pure sum of harmonics (closed-form solvers need that).
  bool harmonic_only() const { return !series_; }
  /// The series' sample times (one period of a periodic series); next_breakpoint() repeats them.
  const std::vector<double>& breakpoints() const;
  /// The first time strictly after t where F or a low derivative may be discontinuous (a sample
  /// time of the series): adaptive solvers stop there instead of stepping across.
  double next_breakpoint(double t) const;

  /// The one harmonic term of a harmonic-only axis with a single term, else nullptr; with
  /// cos(phi) and sin(phi) of that term (Forcing::value shares one sincos between the axes).
  const Harmonic* single_term() const {
    return !series_ && harmonics_.size() == 1 ? harmonics_.data() : nullptr;
  }
  double cos_phi() const { return cos_phi_; }
  double sin_phi() const { return sin_phi_; }

private:
  void cache_phase();
  std::vector<Harmonic> harmonics_;
  std::shared_ptr<const Series> series_;
  double cos_phi_ = 1.0, sin_phi_ = 0.0; // of harmonics_[0]
};

/// Both axes: F(t) = (F_x(t), F_y(t)).
struct Forcing {
  AxisForcing x;
  AxisForcing y;
  Vec2 value(double t) const; ///< (F_x(t), F_y(t))
  Vec2 rate(double t) const;  ///< (F_x'(t), F_y'(t))
  double max_frequency() const;
  bool harmonic_only() const { return x.harmonic_only() && y.harmonic_only(); }
  /// The first breakpoint of either axis strictly after t (infinity when none).
  double next_breakpoint(double t) const;
};

/// The common period T = 2 pi / gcd(Omega_1, Omega_2, ...) of the given frequencies, where one
/// exists with T no longer than `max_cycles` times the longest single period 2 pi / min(Omega)
/// (Omega_x = 0.3, Omega_y = 0.2 gives 20 pi: 3 and 2 cycles). Frequencies are compared to a
/// relative tolerance of 1e-12. An empty list (no forcing) has no period: nullopt.
std::optional<double> common_period(const std::vector<double>& Omegas, int max_cycles = 1000);

} // namespace coulomb2d
