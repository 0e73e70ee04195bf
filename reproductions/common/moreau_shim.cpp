// Temporary: only compiled while solver/src has no Moreau-Jean file (see ../CMakeLists.txt).
#include "coulomb2d/solve.hpp"

namespace coulomb2d {

Solution solve_exact_moreau(const Scene&, const SolveOptions&) {
  Solution s;
  s.solver = "exact/moreau";
  s.status = Status::non_finite;
  s.message = "the Moreau-Jean solver is not built yet (reproductions/common/moreau_shim.cpp)";
  return s;
}

} // namespace coulomb2d
