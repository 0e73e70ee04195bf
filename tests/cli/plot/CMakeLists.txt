# `coulomb2d run SCENE --plot DIR [--model M,M2,...]` (docs/run.md, "Plots"; plot_cli.py says what
# it checks). Needs gnuplot, as the reproductions do.
add_test(NAME cli_plot
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/plot_cli.py
                 $<TARGET_FILE:coulomb2d> ${PROJECT_SOURCE_DIR}/reproductions/scenes)
set_tests_properties(cli_plot PROPERTIES LABELS cli TIMEOUT 300)
