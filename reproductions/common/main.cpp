// The executable of one figure reproduction; the figure name comes from the build.
#include "figures.hpp"
int main(int argc, char** argv) {
  return coulomb2d::repro::figure_main(COULOMB2D_FIGURE, argc, argv, COULOMB2D_DEFAULT_OUT);
}
