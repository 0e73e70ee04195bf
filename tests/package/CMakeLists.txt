# The installed package (label `package`): install into a temporary prefix, move it, build and
# run examples/cpp against it, import the installed Python module (check_package.py).
set(package_python_args)
if(TARGET coulomb2d_python)
  set(package_python_args --python ${Python_EXECUTABLE} --python-dir ${COULOMB2D_PYTHON_INSTALL_DIR})
endif()
add_test(NAME package_install
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_package.py
                 --cmake ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --source ${PROJECT_SOURCE_DIR}
                 --work ${CMAKE_CURRENT_BINARY_DIR}/work --version ${PROJECT_VERSION}
                 ${package_python_args})
set_tests_properties(package_install PROPERTIES LABELS package TIMEOUT 600)
