# ctest bench_smoke: the smoke grid of work_precision, then plot.py on its JSON.
# -DEXE=work_precision -DPYTHON=python3 -DPLOT=bench/plot.py -DOUT=BUILD/bench
file(MAKE_DIRECTORY ${OUT})
execute_process(COMMAND ${EXE} --grid=smoke --benchmark_out=${OUT}/benchmark.json
                        --benchmark_out_format=json
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "work_precision --grid=smoke failed: ${rc}")
endif()
execute_process(COMMAND ${PYTHON} ${PLOT} ${OUT}/benchmark.json --out ${OUT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "plot.py failed: ${rc}")
endif()
