# Frequency response by continuation (issue 16): pseudo-arclength continuation of a branch of
# periodic orbits in one scene parameter, with its special points (stop-count changes, unit-circle
# crossings of the multipliers, folds). On top of coulomb2d::orbits, and coulomb2d::sweep for the
# scene at a parameter value (continue_input.hpp: sweep::scene_axis, point_scene; sweep does not
# depend on continuation). Eigen stays in the .cpp files.
file(GLOB continuation_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coulomb2d_continuation ${continuation_sources})
add_library(coulomb2d::continuation ALIAS coulomb2d_continuation)
target_compile_features(coulomb2d_continuation PUBLIC cxx_std_20)
target_include_directories(coulomb2d_continuation PUBLIC
                           $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(coulomb2d_continuation PUBLIC coulomb2d::orbits coulomb2d::sweep
                      coulomb2d::solver nlohmann_json::nlohmann_json
                      PRIVATE coulomb2d_warnings $<BUILD_INTERFACE:Eigen3::Eigen>)
coulomb2d_install_library(coulomb2d_continuation NAME continuation
                          HEADERS ${CMAKE_CURRENT_SOURCE_DIR}/include)
