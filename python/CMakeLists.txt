# The Python module `coulomb2d` (docs/library.md, "Use it from Python"): the pure-Python package
# python/coulomb2d/ around the compiled extension coulomb2d._core (pybind11 + numpy).
# Built for Debian's /usr/bin/python3 (the one with numpy and pybind11); another interpreter with
# -DPython_EXECUTABLE=... . FindPython (not FindPython3) so that the test scripts' Python3 stays.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT COULOMB2D_PIC)
  message(STATUS "coulomb2d: the Python module is not built: it needs COULOMB2D_PIC=ON")
  return()
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "coulomb2d: the Python module is not built: needs pybind11 and the Python "
                 "headers (Debian: pybind11-dev python3-dev) for ${Python_EXECUTABLE}")
  return()
endif()

file(GLOB python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(coulomb2d_python MODULE ${python_sources})
target_link_libraries(coulomb2d_python PRIVATE coulomb2d::solver coulomb2d::reference
                      coulomb2d::orbits coulomb2d::sweep coulomb2d::continuation
                      coulomb2d_warnings)
# build/python/ is an importable tree: build/python/coulomb2d/{__init__.py, ..., _core*.so}
set(COULOMB2D_PYTHON_BUILD_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "")
set_target_properties(coulomb2d_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${COULOMB2D_PYTHON_BUILD_DIR}/coulomb2d)
file(GLOB python_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/coulomb2d/*.py)
foreach(f IN LISTS python_files)
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${COULOMB2D_PYTHON_BUILD_DIR}/coulomb2d/${name} COPYONLY)
endforeach()
target_compile_definitions(coulomb2d_python PRIVATE COULOMB2D_PYTHON_MODULE_NAME=_core)

set(COULOMB2D_PYTHON_INSTALL_DIR
    ${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages
    CACHE STRING "Where the package coulomb2d/ is installed, relative to the prefix")
if(COULOMB2D_INSTALL)
  install(TARGETS coulomb2d_python LIBRARY DESTINATION ${COULOMB2D_PYTHON_INSTALL_DIR}/coulomb2d
          COMPONENT coulomb2d_python)
  install(FILES ${python_files} DESTINATION ${COULOMB2D_PYTHON_INSTALL_DIR}/coulomb2d
          COMPONENT coulomb2d_python)
endif()
