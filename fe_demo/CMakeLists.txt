# fe_demo: the rubber-pad forming demo (thesis §7.2). Parts that need no deal.II build here.

# Constitutive models of the two deformable bodies: J2 finite-strain plasticity for the
# Al 2024 strip and the compressible neo-Hookean pad. Plain Eigen, no deal.II.
file(GLOB FE_MATERIALS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/materials/src/*.cpp)
add_library(fe_demo_materials STATIC ${FE_MATERIALS_SOURCES})
target_include_directories(fe_demo_materials PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/materials/include)
# friction_law_errors for InputError, so bad parameters are reported as everywhere else.
target_link_libraries(fe_demo_materials PUBLIC Eigen3::Eigen friction_law_errors PRIVATE project_warnings)
set_target_properties(fe_demo_materials PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Bend-radius measurement (circle fits, arc selection) and the springback reference.
add_subdirectory(measure)

# Contact kernels (rigid tool surfaces, deformable quadratic master segments) with the friction
# law taken through the public C API only, as an outside FE code does. No deal.II.
file(GLOB FE_CONTACT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/contact/src/*.cpp)
add_library(fe_demo_contact STATIC ${FE_CONTACT_SOURCES})
target_include_directories(fe_demo_contact PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/contact/include)
# friction_law_errors PUBLIC because the kernels document InputError and NumericalError and
# callers catch them. The law itself comes from static_friction_plugin.
target_link_libraries(fe_demo_contact
  PUBLIC Eigen3::Eigen static_friction_plugin friction_law_errors
  PRIVATE nlohmann_json::nlohmann_json project_warnings)
set_target_properties(fe_demo_contact PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The layering rule, checked at configure time: the contact kernels and the materials use the
# friction law as an outside FE code does, through the plugin's C API, never the model.
foreach(_target fe_demo_contact fe_demo_materials)
  get_target_property(_links ${_target} LINK_LIBRARIES)
  foreach(_forbidden friction_law_model friction_law_fit friction_law_runtime)
    if(_forbidden IN_LIST _links)
      message(FATAL_ERROR "${_target} must not link ${_forbidden}: the demo takes the law through static_friction_plugin")
    endif()
  endforeach()
endforeach()

# The deal.II program. deal.II comes from Debian's libdeal.ii-dev (scripts/setup.sh installs it).
# One interface target carries it: the release library and its include folders as SYSTEM
# includes, so deal.II's own headers are not held to this project's warning flags.
find_package(deal.II 9.4 REQUIRED HINTS /usr/share/cmake/deal.II)
if(NOT TARGET ${DEAL_II_TARGET_RELEASE})
  include(${DEAL_II_TARGET_CONFIG})  # the imported library with its own link dependencies
endif()
add_library(dealii_release INTERFACE)
target_link_libraries(dealii_release INTERFACE ${DEAL_II_TARGET_RELEASE})
target_include_directories(dealii_release SYSTEM INTERFACE ${DEAL_II_INCLUDE_DIRS})
add_subdirectory(solver)
