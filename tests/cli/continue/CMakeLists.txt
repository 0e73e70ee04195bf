# `coulomb2d continue` (issue 16): the JSON, --out, bad input, a branch that ends.
add_test(NAME cli_continue COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/continue_cli.py
                                   $<TARGET_FILE:coulomb2d>)
set_tests_properties(cli_continue PROPERTIES LABELS cli TIMEOUT 300)
