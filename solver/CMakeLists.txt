# The one library: scene, friction models, integrators, analysis.
# Heavy templates (Boost.Odeint, Eigen) stay inside few .cpp files; the headers are light.
file(GLOB solver_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coulomb2d_solver ${solver_sources})
add_library(coulomb2d::solver ALIAS coulomb2d_solver)
target_compile_features(coulomb2d_solver PUBLIC cxx_std_20) # also for consumers of the installed headers
target_include_directories(coulomb2d_solver PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated/include>) # coulomb2d/version.hpp
# Public: nlohmann_json (output.hpp). Private: the rest; Boost and Eigen are header-only, so they
# never reach a consumer of the installed library (cmake/Coulomb2dInstall.cmake).
target_link_libraries(coulomb2d_solver
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE coulomb2d_warnings $<BUILD_INTERFACE:Boost::headers> $<BUILD_INTERFACE:Eigen3::Eigen>
          GSL::gsl tomlplusplus::tomlplusplus)
coulomb2d_install_library(coulomb2d_solver NAME solver HEADERS ${CMAKE_CURRENT_SOURCE_DIR}/include)

# Boost 1.74's uBLAS (the state type of odeint's rosenbrock4) uses std::allocator::construct,
# removed in C++20: this one file is compiled as C++17 (its headers are C++17-clean).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/xia_rosenbrock.cpp
                            PROPERTIES COMPILE_OPTIONS "-std=c++17")
