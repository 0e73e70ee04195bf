# The installed CMake package (docs/library.md): `cmake --install BUILD --prefix P` puts
#   P/include/coulomb2d/...              the public headers (and the generated version.hpp)
#   P/lib/libcoulomb2d_<name>.a          the libraries, exported as coulomb2d::<name>
#   P/bin/coulomb2d                      the command, exported as coulomb2d::coulomb2d
#   P/lib/cmake/coulomb2d/               coulomb2dConfig.cmake, its version file and the targets
# so that a consumer writes find_package(coulomb2d 0.1 REQUIRED) and links coulomb2d::solver.
include(CMakePackageConfigHelpers)

set(COULOMB2D_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/coulomb2d CACHE STRING
    "Where coulomb2dConfig.cmake is installed, relative to the prefix")

# The libraries are linked into the Python module (a shared object): position-independent code
# when it is built (COULOMB2D_PIC). -fno-semantic-interposition keeps GCC's inlining of our own
# functions as without -fPIC.
option(COULOMB2D_PIC "Position-independent code for the libraries (the Python module needs it)"
       ${COULOMB2D_BUILD_PYTHON})
function(coulomb2d_pic target)
  if(NOT COULOMB2D_PIC)
    return()
  endif()
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -fno-semantic-interposition)
  endif()
endfunction()

# coulomb2d_install_library(<target> NAME <name> [HEADERS <dir>] [DEPENDENCIES <pkg>...])
# A library of the package: exported as coulomb2d::<name> (give the build tree the same alias:
# add_library(coulomb2d::<name> ALIAS <target>)), its headers copied from <dir> (the folder that
# holds coulomb2d/, e.g. ${CMAKE_CURRENT_SOURCE_DIR}/include). Its include directory must be given
# as $<BUILD_INTERFACE:...> (the installed one is added here). A private dependency that is not
# header-only (a static library's consumers link it) is named by DEPENDENCIES, as find_package
# arguments ("GSL", "Eigen3 3.4 NO_MODULE"): the config file finds it for the consumer;
# link header-only ones as $<BUILD_INTERFACE:...>.
#   Example (orbits/CMakeLists.txt):
#     add_library(coulomb2d_orbits ${sources})
#     add_library(coulomb2d::orbits ALIAS coulomb2d_orbits)
#     target_include_directories(coulomb2d_orbits PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
#     target_link_libraries(coulomb2d_orbits PUBLIC coulomb2d::solver PRIVATE coulomb2d_warnings)
#     coulomb2d_install_library(coulomb2d_orbits NAME orbits HEADERS ${CMAKE_CURRENT_SOURCE_DIR}/include)
function(coulomb2d_install_library target)
  cmake_parse_arguments(arg "" "NAME;HEADERS" "DEPENDENCIES" ${ARGN})
  if(NOT arg_NAME)
    message(FATAL_ERROR "coulomb2d_install_library(${target}): NAME is required")
  endif()
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${arg_NAME})
  if(arg_DEPENDENCIES)
    set_property(GLOBAL APPEND PROPERTY COULOMB2D_PACKAGE_DEPENDENCIES ${arg_DEPENDENCIES})
  endif()
  target_include_directories(${target} INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  coulomb2d_pic(${target})
  if(NOT COULOMB2D_INSTALL)
    return()
  endif()
  install(TARGETS ${target} EXPORT coulomb2dTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT coulomb2d_development
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT coulomb2d_runtime
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT coulomb2d_runtime)
  if(arg_HEADERS)
    install(DIRECTORY ${arg_HEADERS}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
            COMPONENT coulomb2d_development FILES_MATCHING PATTERN "*.hpp")
  endif()
endfunction()

# The version header: COULOMB2D_VERSION_STRING etc. from project(VERSION ...).
configure_file(${CMAKE_CURRENT_LIST_DIR}/version.hpp.in
               ${PROJECT_BINARY_DIR}/generated/include/coulomb2d/version.hpp @ONLY)

# Dependencies a consumer of the installed package needs (find_dependency in the config file):
# those of the public headers (nlohmann_json: output.hpp) and the compiled private ones, whose
# code a consumer of the static libraries links (GSL, toml++). Header-only private dependencies
# (Boost, Eigen) are linked as $<BUILD_INTERFACE:...> and never reach a consumer. A library with
# another one names it: coulomb2d_install_library(... DEPENDENCIES "Pkg 1.2").
set_property(GLOBAL PROPERTY COULOMB2D_PACKAGE_DEPENDENCIES "nlohmann_json 3.10" GSL tomlplusplus)

# Writes and installs the package files; called once, at the end of the top-level CMakeLists.
function(coulomb2d_install_package)
  if(NOT COULOMB2D_INSTALL)
    return()
  endif()
  # The build warnings of our own code: a LINK_ONLY entry of every static library (it carries
  # no link items, so a consumer gets nothing from it), hence in the export set.
  install(TARGETS coulomb2d_warnings EXPORT coulomb2dTargets)
  set_target_properties(coulomb2d_warnings PROPERTIES EXPORT_NAME build_warnings)
  install(FILES ${PROJECT_BINARY_DIR}/generated/include/coulomb2d/version.hpp
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/coulomb2d COMPONENT coulomb2d_development)
  install(EXPORT coulomb2dTargets NAMESPACE coulomb2d:: DESTINATION ${COULOMB2D_INSTALL_CMAKEDIR}
          COMPONENT coulomb2d_development)
  set(COULOMB2D_FIND_DEPENDENCIES "")
  get_property(deps GLOBAL PROPERTY COULOMB2D_PACKAGE_DEPENDENCIES)
  list(REMOVE_DUPLICATES deps)
  foreach(dep IN LISTS deps)
    string(APPEND COULOMB2D_FIND_DEPENDENCIES "find_dependency(${dep})\n")
  endforeach()
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/coulomb2dConfig.cmake.in
                                ${PROJECT_BINARY_DIR}/coulomb2dConfig.cmake
                                INSTALL_DESTINATION ${COULOMB2D_INSTALL_CMAKEDIR}
                                PATH_VARS CMAKE_INSTALL_INCLUDEDIR)
  # 0.x: a new minor version may change the API, so only the same minor version is compatible.
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/coulomb2dConfigVersion.cmake
                                   VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/coulomb2dConfig.cmake
                ${PROJECT_BINARY_DIR}/coulomb2dConfigVersion.cmake
          DESTINATION ${COULOMB2D_INSTALL_CMAKEDIR} COMPONENT coulomb2d_development)
endfunction()
