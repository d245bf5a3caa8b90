# fe_demo_solver: the deal.II part of the demo (scenes, mesh input, assembly, Newton, output) and
# the fe-demo program. Each concept is its own translation unit: a deal.II TU takes about a
# minute and 1-2 GB to compile, so small files keep `-j2` builds within the machine.
file(GLOB FE_SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(fe_demo_solver STATIC ${FE_SOLVER_SOURCES})
target_include_directories(fe_demo_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# UMFPACK directly (direct_solver.hpp: the symbolic analysis is kept between Newton iterations);
# Debian's libsuitesparse-dev, which libdeal.ii-dev also needs.
find_library(UMFPACK_LIBRARY NAMES umfpack REQUIRED)
find_path(UMFPACK_INCLUDE_DIR NAMES suitesparse/umfpack.h REQUIRED)
target_include_directories(fe_demo_solver PRIVATE ${UMFPACK_INCLUDE_DIR})
target_link_libraries(fe_demo_solver PUBLIC dealii_release fe_demo_contact fe_demo_materials fe_demo_measure
  PRIVATE ${UMFPACK_LIBRARY} nlohmann_json::nlohmann_json project_warnings)

add_executable(fe-demo ${CMAKE_CURRENT_SOURCE_DIR}/../tools/fe-demo.cpp)
target_link_libraries(fe-demo PRIVATE fe_demo_solver project_warnings)
