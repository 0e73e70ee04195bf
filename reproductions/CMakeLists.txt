# The figure reproductions: one executable per paper figure, each checking itself.
# The figures live in the library coulomb2d_repro (also linked by `coulomb2d reproduce`); each
# executable is common/main.cpp compiled with its figure's name.
file(GLOB repro_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fig*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/denhartog.cpp ${CMAKE_CURRENT_SOURCE_DIR}/beyond_timeseries.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/map_*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/shaw.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/alpha_convergence.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/frf.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/common/*.cpp)
list(REMOVE_ITEM repro_sources ${CMAKE_CURRENT_SOURCE_DIR}/common/main.cpp)
# The independent reference (tests/independent/lib: a second implementation of the exact law,
# only GSL): Figs. 6-8 check the exact solver's events, sticks and amplitudes against it
# (common/independent_check.hpp). Added here, before tests/ and bench/, which then reuse it.
if(NOT TARGET coulomb2d_independent)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/independent/lib ${PROJECT_BINARY_DIR}/independent-lib)
endif()
add_library(coulomb2d_repro STATIC ${repro_sources})
target_include_directories(coulomb2d_repro PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(coulomb2d_repro PUBLIC coulomb2d::solver coulomb2d::reference coulomb2d::sweep
                      nlohmann_json::nlohmann_json PRIVATE coulomb2d::orbits coulomb2d::continuation coulomb2d::outputs
                      coulomb2d::independent coulomb2d_warnings)
target_compile_definitions(coulomb2d_repro PRIVATE
  COULOMB2D_REPRO_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/scenes")

# The figure executables and their tests (COULOMB2D_BUILD_REPRODUCTIONS); the library above is
# also built for the command alone. gnuplot renders the figures at run time.
if(NOT COULOMB2D_BUILD_REPRODUCTIONS)
  return()
endif()
find_program(GNUPLOT_EXECUTABLE gnuplot REQUIRED)

set(repro_figures fig3 fig4 fig5 fig6 fig7 fig8 denhartog beyond_timeseries alpha_convergence
    map_denhartog map_elliptic shaw frf)
foreach(fig IN LISTS repro_figures)
  add_executable(${fig} ${CMAKE_CURRENT_SOURCE_DIR}/common/main.cpp)
  target_link_libraries(${fig} PRIVATE coulomb2d_repro coulomb2d_warnings)
  # In bin/: <build>/reproductions/<figure> is the figure's output folder.
  set_target_properties(${fig} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  target_compile_definitions(${fig} PRIVATE COULOMB2D_FIGURE="${fig}"
                             COULOMB2D_DEFAULT_OUT="${CMAKE_BINARY_DIR}/reproductions/${fig}")
  add_test(NAME reproduction_${fig}
           COMMAND ${fig} --out ${CMAKE_BINARY_DIR}/reproductions/${fig})
  set_tests_properties(reproduction_${fig} PROPERTIES LABELS "reproduction" TIMEOUT 120)
  if(NOT fig STREQUAL "fig3")
    # The full convergence study (alpha up to 1e7, finer dt and rtol): minutes, not seconds;
    # it prints its progress (case i of n, elapsed, remaining).
    add_test(NAME reproduction_${fig}_full
             COMMAND ${fig} --full --out ${CMAKE_BINARY_DIR}/reproductions/${fig}-full)
    set_tests_properties(reproduction_${fig}_full PROPERTIES LABELS "slow;full-study"
                         TIMEOUT 3600)
  endif()
endforeach()
