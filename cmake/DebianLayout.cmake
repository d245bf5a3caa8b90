# CPack pre-build script (StaticFrictionPackaging.cmake), run on each staged package:
#  - the docs move from share/doc/static_friction (the install's name) to share/doc/<Debian
#    package name>, with the licence there as `copyright`, as Debian's policy has it;
#  - the pkg-config file names the prefix /usr itself instead of finding it from its own place,
#    so the flags it gives are the plain system ones (-I/usr/include is then dropped by pkg-config).
foreach(group_and_package main:static-friction cli:static-friction-cli)
  string(REPLACE ":" ";" pair ${group_and_package})
  list(GET pair 0 group)
  list(GET pair 1 package)
  set(usr ${CPACK_TEMPORARY_DIRECTORY}/${group}${CPACK_PACKAGING_INSTALL_PREFIX})
  if(NOT IS_DIRECTORY ${usr})
    continue()
  endif()
  set(docs ${usr}/share/doc/${package})
  if(IS_DIRECTORY ${usr}/${CPACK_STATIC_FRICTION_DOCDIR})
    file(RENAME ${usr}/${CPACK_STATIC_FRICTION_DOCDIR} ${docs})
  endif()
  file(MAKE_DIRECTORY ${docs})
  file(COPY_FILE ${CPACK_STATIC_FRICTION_LICENSE} ${docs}/copyright)
  file(GLOB pc_files ${usr}/*/pkgconfig/*.pc ${usr}/*/*/pkgconfig/*.pc)
  foreach(pc ${pc_files})
    file(READ ${pc} text)
    string(REGEX REPLACE "prefix=\\\${pcfiledir}[^\n]*" "prefix=${CPACK_PACKAGING_INSTALL_PREFIX}" text "${text}")
    file(WRITE ${pc} "${text}")
  endforeach()
endforeach()
