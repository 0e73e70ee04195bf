# coulomb2d-mpi: a sweep over the ranks of an MPI job (Debian's OpenMPI, the MPI C API). Optional:
# without MPI the rest of the project builds and this executable is skipped.
# The C API from C++ (MPI::MPI_CXX without the removed MPI-2 C++ bindings).
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI COMPONENTS CXX)
find_package(CLI11 REQUIRED)
if(NOT MPI_CXX_FOUND)
  message(STATUS "coulomb2d-mpi not built: no MPI found (Debian: libopenmpi-dev openmpi-bin)")
  return()
endif()
add_executable(coulomb2d-mpi ${CMAKE_CURRENT_SOURCE_DIR}/mpi_main.cpp
                             ${CMAKE_CURRENT_SOURCE_DIR}/master_worker.cpp)
target_link_libraries(coulomb2d-mpi PRIVATE coulomb2d::sweep coulomb2d_warnings MPI::MPI_CXX
                      CLI11::CLI11)
set_target_properties(coulomb2d-mpi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
find_program(COULOMB2D_MPIEXEC NAMES mpirun mpiexec HINTS ${MPIEXEC_EXECUTABLE})
