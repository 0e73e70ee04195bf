# A downstream project of the installed coulomb2d package:
#   cmake -S examples/cpp -B build-example -DCMAKE_PREFIX_PATH=/where/coulomb2d/is/installed
#   cmake --build build-example && build-example/fig6_uniform
# or of a coulomb2d source tree inside the project (the libraries alone are configured and built):
#   cmake -S examples/cpp -B build-example -DCOULOMB2D_SOURCE=/path/to/coulomb2d
cmake_minimum_required(VERSION 3.25)
project(coulomb2d_example LANGUAGES CXX)

if(COULOMB2D_SOURCE)
  add_subdirectory(${COULOMB2D_SOURCE} coulomb2d)
else()
  find_package(coulomb2d 0.1 REQUIRED)
endif()

add_executable(fig6_uniform fig6_uniform.cpp)
target_compile_features(fig6_uniform PRIVATE cxx_std_20)
target_link_libraries(fig6_uniform PRIVATE coulomb2d::solver)
