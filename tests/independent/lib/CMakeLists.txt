# The independent reference (tests/independent/lib/include/coulomb2d/independent/reference.hpp):
# a second implementation of the exact law. It reads coulomb2d::Scene (the solver's headers, as
# plain data) and links no solver code: only GSL.
file(GLOB independent_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coulomb2d_independent STATIC ${independent_sources})
add_library(coulomb2d::independent ALIAS coulomb2d_independent)
target_include_directories(coulomb2d_independent PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           ${PROJECT_SOURCE_DIR}/solver/include)
target_link_libraries(coulomb2d_independent PUBLIC GSL::gsl PRIVATE coulomb2d_warnings)

# It shares no code with the solver: no solver symbol in the archive, no solver header or inline
# helper in its sources (no_shared_code.py).
if(COULOMB2D_BUILD_TESTS)
  add_test(NAME independent.NoSharedCode
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/../no_shared_code.py
                   $<TARGET_FILE:coulomb2d_independent> ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(independent.NoSharedCode PROPERTIES LABELS unit TIMEOUT 60)
endif()
