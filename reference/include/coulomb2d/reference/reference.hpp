#pragma once
// All closed-form references (namespace coulomb2d::reference).
#include "coulomb2d/reference/circle.hpp"
#include "coulomb2d/reference/circle_floquet.hpp"
#include "coulomb2d/reference/den_hartog.hpp"
#include "coulomb2d/reference/den_hartog_boundary.hpp"
#include "coulomb2d/reference/den_hartog_floquet.hpp"
#include "coulomb2d/reference/free_decay.hpp"
#include "coulomb2d/reference/linear_flow.hpp"
#include "coulomb2d/reference/parameters.hpp"
#include "coulomb2d/reference/two_stop.hpp"
