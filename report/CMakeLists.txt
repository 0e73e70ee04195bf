# The generated figure report: tests of report/make_report.py and report/readme_numbers.py.
#   report_check   (label report):  the fixture build folder, plus negative cases the checker must catch
#   report_real    (label report):  this build's reproductions; skipped (77) until a results.json exists
#   report_readme_numbers (report): README.md's generated blocks against this build's results
#   report_browser (label browser): headless Chromium screenshots; skipped (77) without /usr/bin/chromium
set(_report_tests ${CMAKE_CURRENT_SOURCE_DIR}/tests)

add_test(NAME report_check
         COMMAND ${Python3_EXECUTABLE} ${_report_tests}/report_check.py --workdir ${CMAKE_CURRENT_BINARY_DIR}/check)
set_tests_properties(report_check PROPERTIES LABELS report TIMEOUT 120)

add_test(NAME report_real
         COMMAND ${Python3_EXECUTABLE} ${_report_tests}/report_real.py --build ${CMAKE_BINARY_DIR}
                 --out ${CMAKE_CURRENT_BINARY_DIR}/real)
set_tests_properties(report_real PROPERTIES LABELS report TIMEOUT 120 SKIP_RETURN_CODE 77)

# The README's generated blocks (report/readme_numbers.py) against this build's results: fails
# when a number in README.md is not what the reproductions measured; skipped (77) until a
# results.json exists. Its negative cases run on their own fixture.
add_test(NAME report_readme_numbers
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/readme_numbers.py
                 --build ${CMAKE_BINARY_DIR} --readme ${PROJECT_SOURCE_DIR}/README.md --check)
set_tests_properties(report_readme_numbers PROPERTIES LABELS report TIMEOUT 60 SKIP_RETURN_CODE 77)
add_test(NAME report_readme_numbers_cases
         COMMAND ${Python3_EXECUTABLE} ${_report_tests}/readme_numbers_check.py)
set_tests_properties(report_readme_numbers_cases PROPERTIES LABELS report TIMEOUT 60)

add_test(NAME report_browser
         COMMAND ${Python3_EXECUTABLE} ${_report_tests}/report_browser.py --workdir ${CMAKE_CURRENT_BINARY_DIR}/browser
                 --build ${CMAKE_BINARY_DIR})
set_tests_properties(report_browser PROPERTIES LABELS browser TIMEOUT 300 SKIP_RETURN_CODE 77)

# Run after the reproductions that exist in this configuration. if(TEST) sees only this
# directory's tests, so ask the reproductions' directory for its list. Issue 5 names the tests
# reproduction_<figure>; a plain <figure> is accepted too. The *_full studies are not waited for.
set(_report_inputs)
set(_other_tests)
if(EXISTS ${PROJECT_SOURCE_DIR}/reproductions/CMakeLists.txt)
  get_property(_other_tests DIRECTORY ${PROJECT_SOURCE_DIR}/reproductions PROPERTY TESTS)
endif()
# Every test of reproductions/ writes BUILD/reproductions/<name>/ (through a staging folder the
# report refuses to read): the report runs after all of them, whichever are in the run (a list of
# names missed map_denhartog, map_elliptic and frf, and report_real read frf.partial-PID).
list(APPEND _report_inputs ${_other_tests})
# The benchmark smoke run writes BUILD/bench/; the stress grid BUILD/stress/.
foreach(dir bench tests/stress)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    get_property(_dir_tests DIRECTORY ${PROJECT_SOURCE_DIR}/${dir} PROPERTY TESTS)
    foreach(t bench_smoke stress_grid)
      if(t IN_LIST _dir_tests)
        list(APPEND _report_inputs ${t})
      endif()
    endforeach()
  endif()
endforeach()
if(_report_inputs)
  set_tests_properties(report_real report_browser report_readme_numbers PROPERTIES DEPENDS
                       "${_report_inputs}")
endif()
