# Work-precision benchmarks (issue 6): Google Benchmark executable `work_precision`, the plotting
# script plot.py (stdlib + gnuplot) and the ctest smoke run `bench_smoke` (label benchmark).
find_package(benchmark REQUIRED)
# The truth of Figs. 6 and 7-left is the independent reference (tests/independent/lib): added here
# when the tests are not built.
if(NOT TARGET coulomb2d_independent)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/independent/lib ${CMAKE_BINARY_DIR}/independent-lib)
endif()
add_executable(work_precision work_precision.cpp)
target_link_libraries(work_precision PRIVATE coulomb2d::solver coulomb2d::reference coulomb2d::independent
                      benchmark::benchmark coulomb2d_warnings)

# The smoke run: a thin grid in seconds, then the plots, into BUILD/bench/, then the accuracy floors
# (check_floors.py: errors against the truths; the speed floors live in the benchmark's tables) (where the report
# generator looks for benchmark.json, the diagrams and choose.md/choose.json).
add_test(NAME bench_smoke
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:work_precision>
                 -DPYTHON=${Python3_EXECUTABLE} -DPLOT=${CMAKE_CURRENT_SOURCE_DIR}/plot.py
                 -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/check_floors.py
                 -DOUT=${CMAKE_BINARY_DIR}/bench -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke.cmake)
set_tests_properties(bench_smoke PROPERTIES LABELS benchmark TIMEOUT 120)

# The external peer (optional): Siconos' Moreau-Jean on the circle scene beside ours, from Debian's
# python3-siconos (built for the system Python, hence /usr/bin first). Skipped (77) without it.
find_program(COULOMB2D_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT COULOMB2D_SYSTEM_PYTHON3)
  set(COULOMB2D_SYSTEM_PYTHON3 ${Python3_EXECUTABLE})
endif()
add_test(NAME bench_peer_siconos
         COMMAND ${COULOMB2D_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/peer_siconos.py
                 --json ${CMAKE_BINARY_DIR}/bench/benchmark.json --periods 10 --dt 1e-2 5e-3)
set_tests_properties(bench_peer_siconos PROPERTIES LABELS peer SKIP_RETURN_CODE 77 TIMEOUT 300)

# The orbit solver against marching to steady_residual 1e-10 (issue 15), side by side in one run:
# build/bench/orbits_bench (not a ctest: speed lives in benchmarks).
add_executable(orbits_bench orbits_bench.cpp)
target_link_libraries(orbits_bench PRIVATE coulomb2d::solver coulomb2d::orbits benchmark::benchmark
                      coulomb2d_warnings)
# build/bench/continuation_bench: the 200-point frequency response against marching each Omega.
add_executable(continuation_bench continuation_bench.cpp)
target_link_libraries(continuation_bench PRIVATE coulomb2d::continuation benchmark::benchmark
                      coulomb2d_warnings)
