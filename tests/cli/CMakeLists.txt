# Command-line tests of `coulomb2d` and of report/make_report.py (Python, standard library only).
# Each prints `ok`/`FAIL`/`skip` lines and closes with `N passed, M failed, K skipped`.
#   cli_bad_input       the corpus of invalid scenes and unwritable --out folders: exit 2, the file
#                       and key named, nothing written
#   cli_contract        the documented interface: run --json keys and types for every model,
#                       --out files, bad input, unfinished and short runs, the reference commands
#   cli_hostile_outputs no shell, quotes and Latin-1 paths, interrupted / killed / concurrent /
#                       refused writes of run --out and reproduce --out
#   report_hostile      the same for make_report.py --out, and missing or partial reproductions

add_test(NAME cli_bad_input
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.py
                 $<TARGET_FILE:coulomb2d> ${PROJECT_SOURCE_DIR}/tests/scene/invalid)
set_tests_properties(cli_bad_input PROPERTIES LABELS cli TIMEOUT 600)

add_test(NAME cli_contract
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/contract.py
                 $<TARGET_FILE:coulomb2d>)
set_tests_properties(cli_contract PROPERTIES LABELS cli TIMEOUT 300)

# run --out streaming, --sample-dt and the run's limits (docs/run.md); the 10 000-period resident
# memory check under the label slow.
add_test(NAME cli_run_streaming
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_streaming.py
                 $<TARGET_FILE:coulomb2d>)
set_tests_properties(cli_run_streaming PROPERTIES LABELS cli TIMEOUT 300)
add_test(NAME cli_run_streaming_long
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_streaming.py
                 $<TARGET_FILE:coulomb2d> --long)
set_tests_properties(cli_run_streaming_long PROPERTIES LABELS slow TIMEOUT 1500)

# The command-line overrides of `run` (tests/scene/cli_overrides.py; the scene reader's side).
add_test(NAME cli_overrides
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/scene/cli_overrides.py
                 $<TARGET_FILE:coulomb2d>)
set_tests_properties(cli_overrides PROPERTIES LABELS cli TIMEOUT 300)

# Uses the figure executables beside coulomb2d (denhartog, fig3).
add_test(NAME cli_hostile_outputs
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/hostile_outputs.py
                 $<TARGET_FILE:coulomb2d>)
set_tests_properties(cli_hostile_outputs PROPERTIES LABELS cli TIMEOUT 300)

add_test(NAME report_hostile
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/hostile_report.py
                 ${PROJECT_SOURCE_DIR}/report/make_report.py ${PROJECT_SOURCE_DIR}/report/tests/fixture)
set_tests_properties(report_hostile PROPERTIES LABELS report TIMEOUT 300)
