# The installed static_friction as a downstream user gets it (docs/plugin-guide.md): install into a
# temporary prefix (then moved, so the tree must relocate), check the files, build three consumers
# out of tree against that prefix only, and test the Python bindings in fresh virtual environments
# made from the source tree and from the prefix. Label `install`; ctest -L install.
find_program(DEBIAN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT DEBIAN_PYTHON)
  message(STATUS "No /usr/bin/python3: the install tests are not registered")
  return()
endif()
find_program(GFORTRAN_EXECUTABLE gfortran)
set(prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(driver ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/downstream.py)
set(env INSTALL_LIBDIR=${CMAKE_INSTALL_LIBDIR} PYTHONDONTWRITEBYTECODE=1)

add_test(NAME install.into_prefix COMMAND ${CMAKE_COMMAND} -E env ${env} ${driver} install ${PROJECT_BINARY_DIR} ${prefix})
set_tests_properties(install.into_prefix PROPERTIES FIXTURES_SETUP installed_prefix)
add_test(NAME install.files_and_headers
  COMMAND ${CMAKE_COMMAND} -E env ${env} ${driver} files ${prefix} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${CMAKE_C_COMPILER} ${CMAKE_CXX_COMPILER})
add_test(NAME install.find_package_consumer
  COMMAND ${CMAKE_COMMAND} -E env ${env} ${driver} cmake ${prefix} ${work}/cmake ${CMAKE_CXX_COMPILER})
add_test(NAME install.pkg_config_consumer
  COMMAND ${CMAKE_COMMAND} -E env ${env} ${driver} pkgconfig ${prefix} ${work}/pkgconfig ${CMAKE_C_COMPILER})
set(consumer_tests install.files_and_headers install.find_package_consumer install.pkg_config_consumer)
if(GFORTRAN_EXECUTABLE)
  add_test(NAME install.fortran_user_library
    COMMAND ${CMAKE_COMMAND} -E env ${env} ${driver} fortran ${prefix} ${work}/fortran ${CMAKE_C_COMPILER}
            ${GFORTRAN_EXECUTABLE})
  list(APPEND consumer_tests install.fortran_user_library)
endif()

find_program(DPKG_DEB_EXECUTABLE dpkg-deb)
if(DPKG_DEB_EXECUTABLE)
  add_test(NAME install.debian_packages
    COMMAND ${driver} deb ${PROJECT_BINARY_DIR} ${work}/deb ${CMAKE_C_COMPILER})
  set_tests_properties(install.debian_packages PROPERTIES LABELS install TIMEOUT 600)
endif()

# Python bindings (python/): a C program gives the C API's own numbers to compare with.
add_executable(capi_points ${PROJECT_SOURCE_DIR}/python/tests/capi_points.c)
target_link_libraries(capi_points PRIVATE static_friction_plugin project_warnings)
set_target_properties(capi_points PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
set(make_venv ${BASH_EXECUTABLE} ${PROJECT_SOURCE_DIR}/python/make_venv.sh ${DEBIAN_PYTHON})
set(unittest -m unittest discover -s ${PROJECT_SOURCE_DIR}/python/tests -t ${PROJECT_SOURCE_DIR}/python/tests)
# From the source tree, bundling the library of this build.
add_test(NAME install.python_venv_from_tree
  COMMAND ${CMAKE_COMMAND} -E env STATIC_FRICTION_LIBRARY=$<TARGET_SONAME_FILE:static_friction_plugin>
          ${make_venv} ${PROJECT_SOURCE_DIR}/python ${work}/venv_tree)
set_tests_properties(install.python_venv_from_tree PROPERTIES FIXTURES_SETUP python_venv_tree)
add_test(NAME install.python_bindings_from_tree
  COMMAND ${CMAKE_COMMAND} -E env ${env} STATIC_FRICTION_CLI=$<TARGET_FILE:friction-law> CAPI_POINTS=$<TARGET_FILE:capi_points>
          ${work}/venv_tree/bin/python ${unittest})
set_tests_properties(install.python_bindings_from_tree PROPERTIES FIXTURES_REQUIRED python_venv_tree
  WORKING_DIRECTORY ${work})
add_test(NAME install.python_example_plot
  COMMAND ${work}/venv_tree/bin/python ${PROJECT_SOURCE_DIR}/python/examples/plot_mu_s.py ${work}/mu_s_of_p.png)
set_tests_properties(install.python_example_plot PROPERTIES FIXTURES_REQUIRED python_venv_tree
  PASS_REGULAR_EXPRESSION "wrote .*mu_s_of_p.png")
# From the installed prefix: the library and laws of the prefix, the prefix's CLI.
add_test(NAME install.python_venv_from_prefix
  COMMAND ${make_venv} ${prefix}/${CMAKE_INSTALL_DATADIR}/static_friction/python ${work}/venv_prefix)
set_tests_properties(install.python_venv_from_prefix PROPERTIES FIXTURES_REQUIRED installed_prefix
  FIXTURES_SETUP python_venv_prefix)
add_test(NAME install.python_bindings_from_prefix
  COMMAND ${CMAKE_COMMAND} -E env ${env} STATIC_FRICTION_CLI=${prefix}/bin/static-friction CAPI_POINTS=$<TARGET_FILE:capi_points>
          ${work}/venv_prefix/bin/python ${unittest})
set_tests_properties(install.python_bindings_from_prefix PROPERTIES FIXTURES_REQUIRED python_venv_prefix
  WORKING_DIRECTORY ${work})
list(APPEND consumer_tests install.python_venv_from_prefix)

set_tests_properties(${consumer_tests} PROPERTIES FIXTURES_REQUIRED installed_prefix)
set_property(TEST install.into_prefix install.python_venv_from_tree install.python_bindings_from_tree
  install.python_example_plot install.python_bindings_from_prefix ${consumer_tests} APPEND PROPERTY LABELS install)
