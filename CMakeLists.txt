cmake_minimum_required(VERSION 3.25)
project(coulomb2d VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Verification and literature-reproduction suite for the 2-D Coulomb friction oscillator")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(COULOMB2D_WERROR "Treat warnings as errors" OFF)
option(COULOMB2D_FUZZ "Build the libFuzzer target (needs clang)" OFF)

# Warnings on for our code only (third-party headers are included as SYSTEM by their targets).
add_library(coulomb2d_warnings INTERFACE)
target_compile_options(coulomb2d_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<BOOL:${COULOMB2D_WERROR}>:-Werror>)
# GCC 12 reports false -Wrestrict positives inside inlined std::string code at -O2 (GCC PR 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(coulomb2d_warnings INTERFACE -Wno-restrict)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(GSL REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_path(GNUPLOT_IOSTREAM_INCLUDE_DIR gnuplot-iostream.h REQUIRED)
find_program(GNUPLOT_EXECUTABLE gnuplot REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

enable_testing()

add_subdirectory(solver)
add_subdirectory(reference)
add_subdirectory(app)
add_subdirectory(tests)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/reproductions/CMakeLists.txt)
  add_subdirectory(reproductions)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
if(COULOMB2D_FUZZ)
  add_subdirectory(fuzz) # a separate clang build: docs/scene-files.md, "Fuzzing"
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/report/CMakeLists.txt)
  add_subdirectory(report)
endif()
