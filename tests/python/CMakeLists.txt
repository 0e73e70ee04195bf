# pytest of the Python module (label `python`): the built package build/python/coulomb2d on the
# path, the built `coulomb2d` command to compare with, run by the Python the module is built for.
add_test(NAME python_tests
         COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_tests PROPERTIES LABELS python TIMEOUT 600
  ENVIRONMENT "PYTHONPATH=${COULOMB2D_PYTHON_BUILD_DIR};COULOMB2D_CLI=$<TARGET_FILE:coulomb2d>;COULOMB2D_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
