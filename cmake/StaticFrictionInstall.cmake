# Install rules, the CMake package and the pkg-config file of static_friction (docs/plugin-guide.md).
# `cmake --install build --prefix P` lays out, in the GNUInstallDirs layout:
#   lib/libstatic_friction.so.2 (+ .so link)    the plugin, soname = C API ABI version
#   lib/libstatic_friction_runtime.a             the C++ runtime (static_friction::runtime)
#   include/friction_law/                        the C API, the FRIC declaration, the runtime headers
#   lib/cmake/static_friction/, lib/pkgconfig/   find_package and pkg-config files
#   bin/static-friction (+ friction-law link)    the command-line tool
#   share/static_friction/laws/, .../python/     the shipped law files, the Python bindings
#   share/doc/static_friction/                   README, LICENSE, the plugin guide and law-file docs
# Every path installed is relative to the prefix, so the tree can be moved as a whole.
include(CMakePackageConfigHelpers)

# Installing (and CPack) builds nothing: without this, `cpack` would build every target of the
# tree, the forming demo included, although the packages carry only the plugin, runtime and tool.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)

set(STATIC_FRICTION_INSTALL_LAWSDIR ${CMAKE_INSTALL_DATADIR}/static_friction/laws)
set(STATIC_FRICTION_INSTALL_PYTHONDIR ${CMAKE_INSTALL_DATADIR}/static_friction/python)
set(STATIC_FRICTION_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/static_friction)

install(TARGETS static_friction_plugin friction_law_runtime EXPORT static_frictionTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT plugin NAMELINK_COMPONENT development
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(_headers ${PROJECT_SOURCE_DIR}/friction_law/include/friction_law)
install(FILES ${_headers}/friction_law.h ${_headers}/abaqus_fric.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/friction_law COMPONENT development)
install(DIRECTORY ${_headers}/runtime DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/friction_law
  COMPONENT development FILES_MATCHING PATTERN "*.hpp")

install(EXPORT static_frictionTargets NAMESPACE static_friction::
  DESTINATION ${STATIC_FRICTION_INSTALL_CMAKEDIR} COMPONENT development)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/static_frictionConfig.cmake.in
  ${PROJECT_BINARY_DIR}/static_frictionConfig.cmake
  INSTALL_DESTINATION ${STATIC_FRICTION_INSTALL_CMAKEDIR}
  PATH_VARS STATIC_FRICTION_INSTALL_LAWSDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/static_frictionConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/static_frictionConfig.cmake
  ${PROJECT_BINARY_DIR}/static_frictionConfigVersion.cmake
  DESTINATION ${STATIC_FRICTION_INSTALL_CMAKEDIR} COMPONENT development)

# pkg-config: the prefix is found from the .pc file's own place (${pcfiledir}), so it moves with it.
file(RELATIVE_PATH STATIC_FRICTION_PC_PREFIX_FROM_PCFILEDIR
  /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
configure_file(${CMAKE_CURRENT_LIST_DIR}/static_friction.pc.in ${PROJECT_BINARY_DIR}/static_friction.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/static_friction.pc
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT development)

# The tool, and friction-law as a link to it for the scripts that call it by that name.
install(TARGETS friction-law RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT cli)
install(CODE "file(CREATE_LINK static-friction
  \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/friction-law\" SYMBOLIC)"
  COMPONENT cli)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/friction_law/laws/ DESTINATION ${STATIC_FRICTION_INSTALL_LAWSDIR}
  COMPONENT laws FILES_MATCHING PATTERN "*.json")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/python/ DESTINATION ${STATIC_FRICTION_INSTALL_PYTHONDIR}
  COMPONENT python PATTERN "__pycache__" EXCLUDE PATTERN "*.egg-info" EXCLUDE PATTERN "build" EXCLUDE
  PATTERN "tests" EXCLUDE)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/LICENSE
  ${PROJECT_SOURCE_DIR}/docs/plugin-guide.md ${PROJECT_SOURCE_DIR}/docs/law-file.md
  DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT docs)
