# The long fuzz run, part of the stress label of the main build (included by tests/CMakeLists.txt):
# fuzz/run_long.sh builds the libFuzzer targets with clang in build/fuzz-long/ and runs
# scene_fuzz for 10 minutes and series_fuzz for 3, one worker each (docs/scene-files.md,
# "Fuzzing the parser", has what it ran and found). Registered only where clang is installed.
find_program(COULOMB2D_CLANGXX clang++)
if(COULOMB2D_CLANGXX)
  add_test(NAME scene_fuzz_long
           COMMAND ${CMAKE_CURRENT_LIST_DIR}/run_long.sh ${PROJECT_SOURCE_DIR}
                   ${PROJECT_BINARY_DIR}/fuzz-long 600 180)
  set_tests_properties(scene_fuzz_long PROPERTIES LABELS stress TIMEOUT 1800)
else()
  message(STATUS "scene_fuzz_long (label stress) not registered: clang++ not found")
endif()
