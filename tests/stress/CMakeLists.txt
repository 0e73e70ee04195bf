# The extremes grids: minutes, not hours; not part of the default test run (label `stress`).
add_executable(stress_grid stress_grid.cpp)
target_link_libraries(stress_grid PRIVATE coulomb2d::solver coulomb2d_warnings)
add_test(NAME stress_grid COMMAND stress_grid ${PROJECT_BINARY_DIR}/stress)
set_tests_properties(stress_grid PROPERTIES LABELS stress TIMEOUT 1800)

# Stick-slip at the breakaway threshold (tests/exact/near_threshold.hpp), cross-checked against the
# 1-D analytic solver and GSL (tests/exact/sigma_reference.hpp).
add_executable(near_threshold_grid near_threshold_grid.cpp)
target_link_libraries(near_threshold_grid PRIVATE coulomb2d::solver coulomb2d_warnings GSL::gsl)
add_test(NAME near_threshold_grid COMMAND near_threshold_grid ${PROJECT_BINARY_DIR}/stress)
set_tests_properties(near_threshold_grid PROPERTIES LABELS stress TIMEOUT 900)
