#pragma once
// Eq. (23): the input force F_in = F(t) - xi v - x, per axis (at rest: F(t) - x). Shared by Xia's
// model and the exact model.
#include "coulomb2d/scene.hpp"

namespace coulomb2d {

inline Vec2 input_force(const System& sys, Vec2 forcing, Vec2 position, Vec2 velocity) {
  return {forcing.x - sys.xi_x * velocity.x - position.x,
          forcing.y - sys.xi_y * velocity.y - position.y};
}

} // namespace coulomb2d
