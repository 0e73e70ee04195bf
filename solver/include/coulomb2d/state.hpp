#pragma once
// The state (x, y, x', y') of the dimensionless oscillator, Eqs. (10)-(11).
// A plain std::array so that Boost.Odeint uses it without adaptors.
#include <array>
#include <cstddef>

#include "coulomb2d/vec2.hpp"

namespace coulomb2d {

using State = std::array<double, 4>;
inline constexpr std::size_t ix = 0, iy = 1, ivx = 2, ivy = 3;

constexpr Vec2 position(const State& s) {
  return {s[ix], s[iy]};
}
constexpr Vec2 velocity(const State& s) {
  return {s[ivx], s[ivy]};
}
constexpr State make_state(Vec2 q, Vec2 v) {
  return {q.x, q.y, v.x, v.y};
}

} // namespace coulomb2d
