# GoogleTest unit tests, one executable per folder (tests/<area>/*.cpp -> <area>_tests),
# discovered by ctest at test time so that the build does not run them.
find_package(GTest REQUIRED)
include(GoogleTest)

function(coulomb2d_test_folder area)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${area}_tests ${sources})
  target_link_libraries(${area}_tests PRIVATE coulomb2d::solver coulomb2d_warnings
                        GTest::gtest_main ${ARGN})
  target_compile_definitions(${area}_tests PRIVATE
    COULOMB2D_SOURCE_DIR="${PROJECT_SOURCE_DIR}" COULOMB2D_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}")
  # Names carry the area (ctest -R '^scene\.'); a list-valued LABELS would be split by
  # gtest_discover_tests' PROPERTIES in CMake 3.25.
  gtest_discover_tests(${area}_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "${area}."
                       PROPERTIES LABELS unit TIMEOUT 300)
endfunction()

# The independent reference (a library in independent/lib, its tests in independent/*.cpp); the
# reproductions may have added it already.
if(NOT TARGET coulomb2d_independent)
  add_subdirectory(independent/lib)
endif()

coulomb2d_test_folder(solver)
coulomb2d_test_folder(scene)
coulomb2d_test_folder(exact coulomb2d::reference coulomb2d::independent GSL::gsl)
coulomb2d_test_folder(reference coulomb2d::reference)
coulomb2d_test_folder(extremes coulomb2d::reference)
coulomb2d_test_folder(forcing)
coulomb2d_test_folder(agreement coulomb2d::reference)
coulomb2d_test_folder(outputs coulomb2d::outputs)
coulomb2d_test_folder(independent coulomb2d::independent coulomb2d::reference)
# Its larger random set (label slow, left out of CI).
add_executable(independent_slow_tests independent/slow/random_agreement_test.cpp
                                      independent/slow/rotating_threshold_slow_test.cpp)
target_link_libraries(independent_slow_tests PRIVATE coulomb2d::solver coulomb2d::independent
                      coulomb2d_warnings GTest::gtest_main)
gtest_discover_tests(independent_slow_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "independent."
                     PROPERTIES LABELS slow TIMEOUT 900)

# Mutation testing (label mutation, left out of CI and of scripts/test.sh): every deliberate
# physics bug of mutation/mutants.json must make the CI test command fail (mutation/mutate.py).
add_test(NAME mutation COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mutation/mutate.py
                               --work ${CMAKE_BINARY_DIR}/mutation)
set_tests_properties(mutation PROPERTIES LABELS mutation TIMEOUT 14400)
coulomb2d_test_folder(sweep coulomb2d::sweep coulomb2d::reference)

coulomb2d_test_folder(orbits coulomb2d::orbits coulomb2d::reference Eigen3::Eigen)
coulomb2d_test_folder(continuation coulomb2d::continuation coulomb2d::reference coulomb2d::sweep)
add_test(NAME cli_orbit COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/orbits/orbit_cli.py
                                $<TARGET_FILE:coulomb2d> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_orbit PROPERTIES LABELS cli TIMEOUT 300)
coulomb2d_test_folder(recording) # solver output: recording, streaming, --sample-dt, the run budget

add_subdirectory(stress)
include(${PROJECT_SOURCE_DIR}/fuzz/stress.cmake) # the long fuzz run (label stress)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
add_subdirectory(cli/sweep) # `coulomb2d sweep`, `coulomb2d-mpi sweep` (issue 16)
add_subdirectory(cli/continue) # `coulomb2d continue` (issue 16)
add_subdirectory(cli/plot) # `coulomb2d run --plot`
add_subdirectory(package) # install into a temporary prefix, build examples/cpp against it
if(TARGET coulomb2d_python)
  add_subdirectory(python) # pytest of the Python module
endif()
