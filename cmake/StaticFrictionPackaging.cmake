# Debian packages by CPack (`cpack --config build/CPackConfig.cmake -G DEB`, scripts/package.sh):
#   static-friction      the plugin, its headers, CMake and pkg-config files, the law files, the
#                        Python bindings and the docs. Depends on libc6, libstdc++6 and libgcc-s1
#                        only, so an FE site installs it without the model's numerical libraries.
#   static-friction-cli  the static-friction tool (and friction-law). It carries the models of the
#                        thesis, which need GSL and FFTW: a separate package keeps them off
#                        machines that only run analyses.
# The dependencies come from dpkg-shlibdeps on the installed binaries; tests/install checks them.
set(CPACK_PACKAGE_NAME static-friction)
set(CPACK_PACKAGE_VENDOR "The static-friction authors")
set(CPACK_PACKAGE_CONTACT "The static-friction authors <static-friction@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Static friction law for rubber-metal contact, for FE codes")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_GROUPING ONE_PER_GROUP)
foreach(component PLUGIN DEVELOPMENT LAWS PYTHON DOCS)
  set(CPACK_COMPONENT_${component}_GROUP main)
endforeach()
set(CPACK_COMPONENT_CLI_GROUP cli)
set(CPACK_DEBIAN_MAIN_PACKAGE_NAME static-friction)
set(CPACK_DEBIAN_CLI_PACKAGE_NAME static-friction-cli)
set(CPACK_DEBIAN_MAIN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_CLI_PACKAGE_SECTION science)
set(CPACK_DEBIAN_CLI_PACKAGE_DEPENDS "static-friction (= ${PROJECT_VERSION})")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# A shlibs file for packages built against the library, and the ldconfig trigger.
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_COMPONENT_GROUP_MAIN_DESCRIPTION
  "The plugin libstatic_friction.so (C API, Abaqus FRIC, FRIC_COEF and VFRICTION), headers,\n CMake and pkg-config files, law files, Python bindings and docs.")
set(CPACK_COMPONENT_GROUP_CLI_DESCRIPTION
  "The static-friction command-line tool: contact models, sweeps, fits and law evaluation.")
# Docs in /usr/share/doc/<package> with the licence as `copyright`; the .pc file with prefix /usr.
set(CPACK_PRE_BUILD_SCRIPTS ${CMAKE_CURRENT_LIST_DIR}/DebianLayout.cmake)
set(CPACK_STATIC_FRICTION_DOCDIR ${CMAKE_INSTALL_DOCDIR})
set(CPACK_STATIC_FRICTION_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
include(CPack)
