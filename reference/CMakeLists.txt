# Closed forms that need no integrator: Den Hartog, the exact circle, permanent stick, shooting.
file(GLOB reference_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coulomb2d_reference ${reference_sources})
add_library(coulomb2d::reference ALIAS coulomb2d_reference)
target_compile_features(coulomb2d_reference PUBLIC cxx_std_20) # also for consumers of the installed headers
target_include_directories(coulomb2d_reference PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(coulomb2d_reference PRIVATE coulomb2d_warnings GSL::gsl
                      $<BUILD_INTERFACE:Boost::headers>)
coulomb2d_install_library(coulomb2d_reference NAME reference HEADERS ${CMAKE_CURRENT_SOURCE_DIR}/include)
