# Command-line tests of `coulomb2d sweep` and `coulomb2d-mpi sweep` (sweep_cli.py says what).
add_test(NAME cli_sweep COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sweep_cli.py
                                $<TARGET_FILE:coulomb2d>)
set_tests_properties(cli_sweep PROPERTIES LABELS cli TIMEOUT 600)
if(TARGET coulomb2d-mpi AND COULOMB2D_MPIEXEC)
  add_test(NAME cli_sweep_mpi
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sweep_cli.py
                   $<TARGET_FILE:coulomb2d> --mpi $<TARGET_FILE:coulomb2d-mpi>
                   --mpirun ${COULOMB2D_MPIEXEC})
  set_tests_properties(cli_sweep_mpi PROPERTIES LABELS "cli;mpi" TIMEOUT 600)
endif()
