cmake_minimum_required(VERSION 3.25)
project(coulomb2d VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Verification and literature-reproduction suite for the 2-D Coulomb friction oscillator")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)

# What to build (docs/library.md, "Build options"). Everything is on in a checkout of its own;
# a project that consumes coulomb2d by add_subdirectory gets the libraries alone.
option(COULOMB2D_BUILD_APP "Build the coulomb2d command" ${PROJECT_IS_TOP_LEVEL})
option(COULOMB2D_BUILD_TESTS "Build the GoogleTest, CLI, package and Python tests" ${PROJECT_IS_TOP_LEVEL})
option(COULOMB2D_BUILD_BENCHMARKS "Build the Google Benchmark work-precision runs" ${PROJECT_IS_TOP_LEVEL})
option(COULOMB2D_BUILD_REPRODUCTIONS "Build the figure reproductions (needs gnuplot)" ${PROJECT_IS_TOP_LEVEL})
option(COULOMB2D_BUILD_REPORT "Register the report generator's tests" ${PROJECT_IS_TOP_LEVEL})
option(COULOMB2D_BUILD_PYTHON "Build the Python module (skipped with a message when pybind11 is missing)"
       ${PROJECT_IS_TOP_LEVEL})
option(COULOMB2D_INSTALL "Install the libraries, headers, command and CMake package" ${PROJECT_IS_TOP_LEVEL})
option(COULOMB2D_FUZZ "Build the libFuzzer target (needs clang; a separate build folder)" OFF)
option(COULOMB2D_BUILD_FUZZ "The same as COULOMB2D_FUZZ" ${COULOMB2D_FUZZ})
option(COULOMB2D_WERROR "Treat warnings as errors" OFF)

# Warnings on for our code only (third-party headers are included as SYSTEM by their targets).
add_library(coulomb2d_warnings INTERFACE)
target_compile_options(coulomb2d_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<BOOL:${COULOMB2D_WERROR}>:-Werror>)
# GCC 12 reports false -Wrestrict positives inside inlined std::string code at -O2 (GCC PR 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(coulomb2d_warnings INTERFACE -Wno-restrict)
endif()

# The libraries' dependencies: nlohmann_json is public (output.hpp); the others are used inside
# the libraries only (cmake/coulomb2dConfig.cmake.in says what a consumer still needs).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(GSL REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
# The heavier ones only for what is built: CLI11 (app), GoogleTest (tests), Google Benchmark
# (bench), gnuplot (reproductions), pybind11 (python), each in its folder.
if(COULOMB2D_BUILD_TESTS OR COULOMB2D_BUILD_BENCHMARKS OR COULOMB2D_BUILD_REPORT)
  find_package(Python3 REQUIRED COMPONENTS Interpreter) # the test and plot scripts (stdlib only)
endif()
# The command links the reproductions' library (`coulomb2d reproduce`).
if(COULOMB2D_BUILD_APP AND NOT COULOMB2D_BUILD_REPRODUCTIONS)
  message(STATUS "coulomb2d: COULOMB2D_BUILD_APP needs the reproductions' library: building it")
endif()
if(COULOMB2D_BUILD_TESTS AND NOT COULOMB2D_BUILD_APP)
  message(STATUS "coulomb2d: the tests need the command: building it (COULOMB2D_BUILD_APP)")
  set(COULOMB2D_BUILD_APP ON)
endif()

include(Coulomb2dInstall) # coulomb2d_install_library(), the package files

if(COULOMB2D_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(solver)
add_subdirectory(reference)
add_subdirectory(sweep) # parameter space: sweeps, MPI, regime maps (docs/sweeps.md)
add_subdirectory(orbits) # periodic orbits and their stability (issue 15)
add_subdirectory(continuation) # frequency response by continuation (issue 16)
if(COULOMB2D_BUILD_APP OR COULOMB2D_BUILD_REPRODUCTIONS)
  add_subdirectory(outputs) # output folders replaced whole, programs run without a shell
  add_subdirectory(reproductions)
endif()
if(COULOMB2D_BUILD_APP)
  add_subdirectory(app)
endif()
if(COULOMB2D_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(COULOMB2D_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(COULOMB2D_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(COULOMB2D_BUILD_FUZZ OR COULOMB2D_FUZZ)
  add_subdirectory(fuzz) # a separate clang build: docs/scene-files.md, "Fuzzing"
endif()
if(COULOMB2D_BUILD_REPORT AND COULOMB2D_BUILD_TESTS)
  add_subdirectory(report)
endif()

coulomb2d_install_package()
