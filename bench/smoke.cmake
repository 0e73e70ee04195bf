# ctest bench_smoke: the smoke grid of work_precision, plot.py on its JSON, then the accuracy
# floors (check_floors.py).
# -DEXE=work_precision -DPYTHON=python3 -DPLOT=bench/plot.py -DCHECK=bench/check_floors.py
# -DOUT=BUILD/bench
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
# the accuracy floors (errors against the truths, not times)
execute_process(COMMAND ${PYTHON} ${CHECK} ${OUT}/benchmark.json RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "check_floors.py: an accuracy floor was missed (the lines marked MISS)")
endif()
