// Quintic Hermite dense output through (x, x', x'') at both ends of each sample interval.
#include "coulomb2d/trajectory.hpp"

#include <algorithm>

namespace coulomb2d {

namespace {

// Position, velocity and acceleration of one coordinate on [t0, t0 + h] at s = (t - t0) / h.
struct Hermite5 {
  double x0, v0, a0, x1, v1, a1, h;

  double value(double s) const {
    const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
    return (1 - 10 * s3 + 15 * s4 - 6 * s5) * x0 + (s - 6 * s3 + 8 * s4 - 3 * s5) * h * v0 +
           0.5 * (s2 - 3 * s3 + 3 * s4 - s5) * h * h * a0 + (10 * s3 - 15 * s4 + 6 * s5) * x1 +
           (-4 * s3 + 7 * s4 - 3 * s5) * h * v1 + 0.5 * (s3 - 2 * s4 + s5) * h * h * a1;
  }
  double rate(double s) const {
    const double s2 = s * s, s3 = s2 * s, s4 = s3 * s;
    return ((-30 * s2 + 60 * s3 - 30 * s4) * x0 + (1 - 18 * s2 + 32 * s3 - 15 * s4) * h * v0 +
            0.5 * (2 * s - 9 * s2 + 12 * s3 - 5 * s4) * h * h * a0 +
            (30 * s2 - 60 * s3 + 30 * s4) * x1 + (-12 * s2 + 28 * s3 - 15 * s4) * h * v1 +
            0.5 * (3 * s2 - 8 * s3 + 5 * s4) * h * h * a1) /
           h;
  }
  double second(double s) const {
    const double s2 = s * s, s3 = s2 * s;
    return ((-60 * s + 180 * s2 - 120 * s3) * x0 + (-36 * s + 96 * s2 - 60 * s3) * h * v0 +
            0.5 * (2 - 18 * s + 36 * s2 - 20 * s3) * h * h * a0 +
            (60 * s - 180 * s2 + 120 * s3) * x1 + (-24 * s + 84 * s2 - 60 * s3) * h * v1 +
            0.5 * (6 * s - 24 * s2 + 20 * s3) * h * h * a1) /
           (h * h);
  }
};

Hermite5 coordinate(const Sample& a, const Sample& b, int k) {
  const double h = b.t - a.t;
  const double aa = k == 0 ? a.accel.x : a.accel.y, ab = k == 0 ? b.accel.x : b.accel.y;
  return {a.state[k], a.state[2 + k], aa, b.state[k], b.state[2 + k], ab, h};
}

} // namespace

std::size_t interval_index(const Solution& sol, double t) {
  const auto& s = sol.samples;
  if (s.size() < 2) return 0;
  auto it =
      std::upper_bound(s.begin(), s.end(), t, [](double tt, const Sample& x) { return tt < x.t; });
  std::size_t i = it == s.begin() ? 0 : static_cast<std::size_t>(it - s.begin()) - 1;
  if (i >= s.size() - 1) {
    i = s.size() - 2;
    while (i > 0 && s[i + 1].t == s[i].t) --i; // the last interval of positive length
  }
  while (i + 1 < s.size() - 1 && s[i + 1].t == s[i].t) ++i;
  return i;
}

State interpolate_in(const Sample& a, const Sample& b, double t) {
  if (b.t <= a.t) return t < b.t ? a.state : b.state;
  const double s = std::clamp((t - a.t) / (b.t - a.t), 0.0, 1.0);
  State out{};
  for (int k = 0; k < 2; ++k) {
    const Hermite5 c = coordinate(a, b, k);
    out[k] = c.value(s);
    out[2 + k] = c.rate(s);
  }
  return out;
}

Vec2 acceleration_in(const Sample& a, const Sample& b, double t) {
  if (b.t <= a.t) return t < b.t ? a.accel : b.accel;
  const double s = std::clamp((t - a.t) / (b.t - a.t), 0.0, 1.0);
  return {coordinate(a, b, 0).second(s), coordinate(a, b, 1).second(s)};
}

State interpolate(const Solution& sol, double t) {
  if (sol.samples.empty()) return {};
  if (sol.samples.size() == 1) return sol.samples.front().state;
  const std::size_t i = interval_index(sol, t);
  return interpolate_in(sol.samples[i], sol.samples[i + 1], t);
}

} // namespace coulomb2d
