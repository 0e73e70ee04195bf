# sweep_bench: the speed of sweeps, points and regime maps (issue 16, "Speed"; docs/sweeps.md).
# Not a test: run by hand when the machine is quiet (mpi_speedup.sh for the MPI ranks).
find_package(benchmark REQUIRED)
add_executable(sweep_bench ${CMAKE_CURRENT_SOURCE_DIR}/sweep_bench.cpp)
target_link_libraries(sweep_bench PRIVATE coulomb2d::sweep benchmark::benchmark coulomb2d_warnings)
set_target_properties(sweep_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_compile_definitions(sweep_bench PRIVATE COULOMB2D_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
