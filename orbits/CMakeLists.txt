# Periodic orbits and their stability (issue 15): the period map with its Jacobian (variational
# equations and saltation matrices), Newton's method on P(s) - s, Floquet multipliers.
# Eigen stays inside the .cpp files; the public headers are light.
file(GLOB orbits_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coulomb2d_orbits ${orbits_sources})
add_library(coulomb2d::orbits ALIAS coulomb2d_orbits)
target_compile_features(coulomb2d_orbits PUBLIC cxx_std_20)
target_include_directories(coulomb2d_orbits PUBLIC
                           $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(coulomb2d_orbits PUBLIC coulomb2d::solver nlohmann_json::nlohmann_json
                      PRIVATE coulomb2d_warnings $<BUILD_INTERFACE:Eigen3::Eigen>
                              $<BUILD_INTERFACE:Boost::headers>)
coulomb2d_install_library(coulomb2d_orbits NAME orbits HEADERS ${CMAKE_CURRENT_SOURCE_DIR}/include)
