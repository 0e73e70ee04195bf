# The generated figure report (issue 7): tests of report/make_report.py.
#   report_check   (label report):  the fixture build folder, plus negative cases the checker must catch
#   report_real    (label report):  this build's reproductions; skipped (77) until a results.json exists
#   report_browser (label browser): headless Chromium screenshots; skipped (77) without /usr/bin/chromium
set(_report_tests ${CMAKE_CURRENT_SOURCE_DIR}/tests)

add_test(NAME report_check
         COMMAND ${Python3_EXECUTABLE} ${_report_tests}/report_check.py --workdir ${CMAKE_CURRENT_BINARY_DIR}/check)
set_tests_properties(report_check PROPERTIES LABELS report TIMEOUT 120)

add_test(NAME report_real
         COMMAND ${Python3_EXECUTABLE} ${_report_tests}/report_real.py --build ${CMAKE_BINARY_DIR}
                 --out ${CMAKE_CURRENT_BINARY_DIR}/real)
set_tests_properties(report_real PROPERTIES LABELS report TIMEOUT 120 SKIP_RETURN_CODE 77)

add_test(NAME report_browser
         COMMAND ${Python3_EXECUTABLE} ${_report_tests}/report_browser.py --workdir ${CMAKE_CURRENT_BINARY_DIR}/browser
                 --build ${CMAKE_BINARY_DIR})
set_tests_properties(report_browser PROPERTIES LABELS browser TIMEOUT 300 SKIP_RETURN_CODE 77)

# Run after the reproductions (and the benchmark smoke run) that exist in this configuration.
set(_report_inputs)
# (issue 5 names the tests reproduction_<figure>; a plain <figure> is accepted too).
foreach(fig fig3 fig4 fig5 fig6 fig7 fig8 denhartog beyond_timeseries)
  foreach(t ${fig} reproduction_${fig})
    if(TEST ${t})
      list(APPEND _report_inputs ${t})
    endif()
  endforeach()
endforeach()
if(_report_inputs)
  set_tests_properties(report_real report_browser PROPERTIES DEPENDS "${_report_inputs}")
endif()
