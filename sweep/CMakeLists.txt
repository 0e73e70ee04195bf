# Parameter space (issue 16): sweeps over scene keys on threads, shards and MPI ranks; regime
# maps. Library coulomb2d::sweep on top of coulomb2d::solver; toml++ stays private.
file(GLOB sweep_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coulomb2d_sweep ${sweep_sources})
add_library(coulomb2d::sweep ALIAS coulomb2d_sweep)
target_include_directories(coulomb2d_sweep PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
find_package(Threads REQUIRED)
target_link_libraries(coulomb2d_sweep
  PUBLIC coulomb2d::solver nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE coulomb2d::orbits coulomb2d_warnings tomlplusplus::tomlplusplus)
coulomb2d_install_library(coulomb2d_sweep NAME sweep HEADERS ${CMAKE_CURRENT_SOURCE_DIR}/include
                          DEPENDENCIES Threads)
if(COULOMB2D_BUILD_APP) # coulomb2d-mpi needs CLI11 and, optionally found, MPI
  add_subdirectory(mpi)
endif()
if(COULOMB2D_BUILD_BENCHMARKS)
  add_subdirectory(bench) # sweep_bench (Google Benchmark)
endif()
