# CPack pre-build script (StaticFrictionPackaging.cmake): in each staged package, the docs move from
# share/doc/static_friction (the install's name) to share/doc/<Debian package name>, and the
# licence is added there as `copyright`, as Debian's policy has it.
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
endforeach()
