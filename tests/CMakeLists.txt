include(GoogleTest)
include_directories(${CMAKE_CURRENT_SOURCE_DIR}/support)

# Physics of the model library: one test file per concept.
file(GLOB MODEL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/model/*.cpp)
add_executable(model_tests ${MODEL_TEST_SOURCES})
target_link_libraries(model_tests PRIVATE friction_law_model GTest::gtest_main project_warnings)
target_compile_definitions(model_tests PRIVATE TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(model_tests DISCOVERY_TIMEOUT 60)

# Sweeps and fits (thesis ch. 7).
file(GLOB FIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fit/*.cpp)
add_executable(fit_tests ${FIT_TEST_SOURCES})
target_link_libraries(fit_tests PRIVATE friction_law_fit GTest::gtest_main project_warnings)
gtest_discover_tests(fit_tests DISCOVERY_TIMEOUT 60)

# The command-line tool, exercised as a user would: run it, parse its JSON, check exit codes.
file(GLOB CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(cli_tests ${CLI_TEST_SOURCES})
target_link_libraries(cli_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main project_warnings)
target_compile_definitions(cli_tests PRIVATE
  FRICTION_LAW_EXE="$<TARGET_FILE:friction-law>"
  SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(cli_tests friction-law)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)

# The runtime on its own: runtime_tests links friction_law_runtime and nothing from the model
# side, so a model dependency sneaking into the runtime fails to link here.
file(GLOB RUNTIME_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/runtime/*.cpp)
add_executable(runtime_tests ${RUNTIME_TEST_SOURCES})
target_link_libraries(runtime_tests PRIVATE friction_law_runtime nlohmann_json::nlohmann_json GTest::gtest_main project_warnings)
target_compile_definitions(runtime_tests PRIVATE
  LAWS_DIR="${FRICTION_LAW_LAWS_DIR}"
  TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(runtime_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS runtime)
target_compile_definitions(cli_tests PRIVATE LAWS_DIR="${FRICTION_LAW_LAWS_DIR}")

# No runtime file may include a model header (the include path would allow it at compile time).
add_test(NAME runtime_includes_no_model_header
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}/friction_law -P ${CMAKE_CURRENT_SOURCE_DIR}/runtime/check_no_model_include.cmake)
add_subdirectory(plugin)

# Every C and C++ source as .clang-format lays it out (skipped without clang-format).
add_test(NAME format_check COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_format.sh)
set_tests_properties(format_check PROPERTIES SKIP_RETURN_CODE 77 LABELS style)

# Constitutive models of the forming demo (fe_demo/materials), no deal.II needed.
add_executable(fe_materials_tests ${CMAKE_CURRENT_SOURCE_DIR}/fe_demo/materials_test.cpp)
target_link_libraries(fe_materials_tests PRIVATE fe_demo_materials GTest::gtest_main project_warnings)
gtest_discover_tests(fe_materials_tests DISCOVERY_TIMEOUT 60)

# fe_demo/contact: rigid and segment contact kernels, friction through the C API (no deal.II).
file(GLOB FE_CONTACT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fe_demo/contact*_test.cpp)
add_executable(fe_contact_tests ${FE_CONTACT_TEST_SOURCES})
target_link_libraries(fe_contact_tests PRIVATE fe_demo_contact GTest::gtest_main project_warnings)
target_compile_definitions(fe_contact_tests PRIVATE LAWS_DIR="${FRICTION_LAW_LAWS_DIR}")
gtest_discover_tests(fe_contact_tests DISCOVERY_TIMEOUT 60)

# fe_demo/measure: circle fits, arc selection, bending reference and the gmsh sources (no deal.II).
add_executable(fe_measure_tests ${CMAKE_CURRENT_SOURCE_DIR}/fe_demo/measure_test.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/fe_demo/profile_csv_test.cpp)
target_link_libraries(fe_measure_tests PRIVATE fe_demo_measure GTest::gtest_main project_warnings)
target_compile_definitions(fe_measure_tests PRIVATE MESHES_DIR="${PROJECT_SOURCE_DIR}/meshes")
gtest_discover_tests(fe_measure_tests DISCOVERY_TIMEOUT 60)

# The deal.II solver of the demo: scene files, mesh checks, and small FE problems run in-process
# (patch test, Newton failure). The verification scenes run the fe-demo program (fe_verification).
file(GLOB FE_SOLVER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fe_demo/solver_*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/fe_demo/scene_test.cpp)
add_executable(fe_solver_tests ${FE_SOLVER_TEST_SOURCES})
target_link_libraries(fe_solver_tests PRIVATE fe_demo_solver nlohmann_json::nlohmann_json GTest::gtest_main project_warnings)
target_compile_definitions(fe_solver_tests PRIVATE SOURCE_DIR="${PROJECT_SOURCE_DIR}" FE_DEMO_EXE="$<TARGET_FILE:fe-demo>")
add_dependencies(fe_solver_tests fe-demo)
gtest_discover_tests(fe_solver_tests DISCOVERY_TIMEOUT 120)

# Verification scenes of the demo against closed forms (docs/fe-demo-verification.md): each test
# runs the coarse CI version of a scene with fe-demo and its post-processor, which exits 1 when
# the FE misses the closed form's tolerance (Hertz a and p0 5 %, Cattaneo-Mindlin c/a 10 %,
# gross sliding F_T/F_N 1 %, stick-test onset 5 %). About 5-30 s each on the 2-core machine.
find_program(BASH_EXECUTABLE bash REQUIRED)
foreach(pair hertz:Hertz mindlin:Mindlin sliding_block:SlidingBlock stick:Stick)
  string(REPLACE ":" ";" pair "${pair}")
  list(GET pair 0 scene)
  list(GET pair 1 test_name)
  add_test(NAME FeVerification.${test_name}
    COMMAND ${CMAKE_COMMAND} -E env FE_DEMO=$<TARGET_FILE:fe-demo> FRICTION_LAW_EXE=$<TARGET_FILE:friction-law>
            ${BASH_EXECUTABLE} ${PROJECT_SOURCE_DIR}/fe_demo/verification/verify.sh ${scene}
            ${CMAKE_CURRENT_BINARY_DIR}/fe_verification/${scene} --coarse)
  set_tests_properties(FeVerification.${test_name} PROPERTIES LABELS fe TIMEOUT 300
    FIXTURES_SETUP fe_verification_${scene})
  list(APPEND FE_VERIFICATION_FIXTURES fe_verification_${scene})
endforeach()
# The same post-processors on those results with a zero tolerance must exit 1: the tests above
# can fail.
add_test(NAME FeVerification.MissedToleranceFails
  COMMAND ${CMAKE_COMMAND} -E env FRICTION_LAW_EXE=$<TARGET_FILE:friction-law>
          ${BASH_EXECUTABLE} ${PROJECT_SOURCE_DIR}/fe_demo/verification/check_tolerance.sh
          ${CMAKE_CURRENT_BINARY_DIR}/fe_verification)
set_tests_properties(FeVerification.MissedToleranceFails PROPERTIES LABELS fe TIMEOUT 120
  FIXTURES_REQUIRED "${FE_VERIFICATION_FIXTURES}")

# The comparison script of the forming demo without fe-demo: its runs, their order on two jobs and
# what it reads from a contact table (tests/fe_demo/compare_test.py, well under a second).
find_program(PYTHON3_EXECUTABLE python3 REQUIRED)
add_test(NAME FeCompare.Unit
  COMMAND ${PYTHON3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fe_demo/compare_test.py -v)
set_tests_properties(FeCompare.Unit PROPERTIES LABELS fe TIMEOUT 60)

# The CalculiX cross-check's deck generator and mid-line reader without ccx: the demo's release
# step for step, the step end times, bad options (tests/fe_demo/crosscheck_test.py, about a second).
add_test(NAME FeCrosscheck.Deck
  COMMAND ${PYTHON3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fe_demo/crosscheck_test.py -v)
set_tests_properties(FeCrosscheck.Deck PROPERTIES LABELS fe TIMEOUT 60)

# The installed tree as a downstream user gets it: find_package, pkg-config, an Abaqus-style
# Fortran user library and the Python bindings, all against a temporary prefix (ctest -L install).
add_subdirectory(install)

# The chapter 7 reproduction: a reduced Table 7.1 sweep (96 tasks, one thread, a few seconds) through
# the sweep and fit code, against the full sweep's eq. 7.1-7.4 (docs/validation.md).
add_executable(reproduction_tests ${CMAKE_CURRENT_SOURCE_DIR}/reproduction/table_7_1_reproduction_test.cpp)
target_link_libraries(reproduction_tests PRIVATE friction_law_fit GTest::gtest_main project_warnings)
target_compile_definitions(reproduction_tests PRIVATE SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(reproduction_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS reproduction TIMEOUT 120)

# The forming demo's headline on the coarse scene (ctest -L headline; docs/fe-demo-verification.md,
# "Headline tests"): one run per model, each held to its recorded R_f after springback, then their
# ordering; and the press's release by retracting the punch. About 20-30 s of CPU time per run.
add_executable(fe_headline_tests ${CMAKE_CURRENT_SOURCE_DIR}/fe_demo/headline_test.cpp)
target_link_libraries(fe_headline_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main project_warnings)
target_compile_definitions(fe_headline_tests PRIVATE SOURCE_DIR="${PROJECT_SOURCE_DIR}" FE_DEMO_EXE="$<TARGET_FILE:fe-demo>"
                           HEADLINE_DIR="${CMAKE_CURRENT_BINARY_DIR}/fe_headline")
add_dependencies(fe_headline_tests fe-demo)
foreach(model Frictionless Coulomb ThesisLawExtrapolated)
  add_test(NAME FeHeadline.${model} COMMAND fe_headline_tests --gtest_filter=FeHeadline.${model})
  set_tests_properties(FeHeadline.${model} PROPERTIES LABELS headline TIMEOUT 300 FIXTURES_SETUP fe_headline_${model})
  list(APPEND FE_HEADLINE_FIXTURES fe_headline_${model})
endforeach()
add_test(NAME FeHeadline.Ordering COMMAND fe_headline_tests --gtest_filter=FeHeadline.Ordering)
set_tests_properties(FeHeadline.Ordering PROPERTIES LABELS headline FIXTURES_REQUIRED "${FE_HEADLINE_FIXTURES}")
add_test(NAME FeRelease.Retract COMMAND fe_headline_tests --gtest_filter=FeRelease.*)
set_tests_properties(FeRelease.Retract PROPERTIES LABELS "headline;fe" TIMEOUT 300)
