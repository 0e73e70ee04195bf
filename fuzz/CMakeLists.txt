# libFuzzer target for the scene parser (clang only; COULOMB2D_FUZZ=ON in a separate build folder).
# How to build and run it: docs/scene-files.md, "Fuzzing the parser".
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "COULOMB2D_FUZZ needs clang: "
          "CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCOULOMB2D_FUZZ=ON")
endif()

# The parser sources are compiled into the target, and toml++ in its header-only mode, so that
# libFuzzer's coverage instrumentation and the sanitizers see all of the parsing code (the
# solver library and Debian's libtomlplusplus.so are not instrumented).
set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
get_target_property(toml_includes tomlplusplus::tomlplusplus INTERFACE_INCLUDE_DIRECTORIES)
add_executable(scene_fuzz ${CMAKE_CURRENT_LIST_DIR}/scene_fuzz.cpp
               ${PROJECT_SOURCE_DIR}/solver/src/scene_file.cpp
               ${PROJECT_SOURCE_DIR}/solver/src/toml_guard.cpp
               ${PROJECT_SOURCE_DIR}/solver/src/scene.cpp
               ${PROJECT_SOURCE_DIR}/solver/src/series_csv.cpp
               ${PROJECT_SOURCE_DIR}/solver/src/forcing.cpp)
target_include_directories(scene_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/solver/include)
target_include_directories(scene_fuzz SYSTEM PRIVATE ${toml_includes})
target_compile_definitions(scene_fuzz PRIVATE TOML_HEADER_ONLY=1)
target_compile_options(scene_fuzz PRIVATE ${fuzz_flags})
target_link_options(scene_fuzz PRIVATE ${fuzz_flags})
target_link_libraries(scene_fuzz PRIVATE coulomb2d_warnings)

# The series reader (CSV text -> Series), the same way.
add_executable(series_fuzz ${CMAKE_CURRENT_LIST_DIR}/series_fuzz.cpp
               ${PROJECT_SOURCE_DIR}/solver/src/series_csv.cpp
               ${PROJECT_SOURCE_DIR}/solver/src/forcing.cpp)
target_include_directories(series_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/solver/include)
target_compile_options(series_fuzz PRIVATE ${fuzz_flags})
target_link_options(series_fuzz PRIVATE ${fuzz_flags})
target_link_libraries(series_fuzz PRIVATE coulomb2d_warnings)

# A bounded run under ctest (label `fuzz`), seeded with the invalid-scene corpus.
set(fuzz_corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus)
file(MAKE_DIRECTORY ${fuzz_corpus})
add_test(NAME scene_fuzz_60s
         COMMAND scene_fuzz -max_total_time=60 -timeout=10 -max_len=4096
                 -dict=${CMAKE_CURRENT_LIST_DIR}/scene.dict
                 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/
                 ${fuzz_corpus} ${PROJECT_SOURCE_DIR}/tests/scene/invalid)
set_tests_properties(scene_fuzz_60s PROPERTIES LABELS fuzz TIMEOUT 300)
