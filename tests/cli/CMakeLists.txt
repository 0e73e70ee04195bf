# Command-line tests of `coulomb2d` (ctest label `cli`): bad input is refused with exit code 2 and
# nothing written, and the shared contract of the command (../shared/checks/contract.py).

add_test(NAME cli_bad_input
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.py
                 $<TARGET_FILE:coulomb2d> ${PROJECT_SOURCE_DIR}/tests/scene/invalid)
set_tests_properties(cli_bad_input PROPERTIES LABELS cli TIMEOUT 600)

set(COULOMB2D_CONTRACT_MODELS "xia,xia-isotropic,exact,moreau" CACHE STRING
    "Models the shared contract checker runs, comma-separated (widened as models arrive)")
set(COULOMB2D_CONTRACT_FLAGS "" CACHE STRING
    "Extra arguments of the shared contract checker, a CMake list (e.g. --skip-reference)")

set(coulomb2d_contract ${PROJECT_SOURCE_DIR}/../shared/checks/contract.py)
if(EXISTS ${coulomb2d_contract})
  add_test(NAME cli_contract
           COMMAND ${Python3_EXECUTABLE} ${coulomb2d_contract} $<TARGET_FILE:coulomb2d>
                   --models ${COULOMB2D_CONTRACT_MODELS} ${COULOMB2D_CONTRACT_FLAGS})
  set_tests_properties(cli_contract PROPERTIES LABELS cli TIMEOUT 900)
else()
  message(STATUS "cli_contract not registered: ${coulomb2d_contract} does not exist")
endif()
