# The extremes grid: minutes, not hours; not part of the default test run (label `stress`).
add_executable(stress_grid stress_grid.cpp)
target_link_libraries(stress_grid PRIVATE coulomb2d::solver coulomb2d_warnings)
add_test(NAME stress_grid COMMAND stress_grid ${PROJECT_BINARY_DIR}/stress)
set_tests_properties(stress_grid PROPERTIES LABELS stress TIMEOUT 1800)
