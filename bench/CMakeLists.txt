# Work-precision benchmarks (issue 6): Google Benchmark executable `work_precision`, the plotting
# script plot.py (stdlib + gnuplot) and the ctest smoke run `bench_smoke` (label benchmark).
add_executable(work_precision work_precision.cpp)
target_link_libraries(work_precision PRIVATE coulomb2d::solver coulomb2d::reference
                      benchmark::benchmark coulomb2d_warnings)

# The smoke run: a thin grid in seconds, then the plots, into BUILD/bench/ (where the report
# generator looks for benchmark.json, the diagrams and choose.md/choose.json).
add_test(NAME bench_smoke
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:work_precision>
                 -DPYTHON=${Python3_EXECUTABLE} -DPLOT=${CMAKE_CURRENT_SOURCE_DIR}/plot.py
                 -DOUT=${CMAKE_BINARY_DIR}/bench -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke.cmake)
set_tests_properties(bench_smoke PROPERTIES LABELS benchmark TIMEOUT 120)
