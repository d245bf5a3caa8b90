# libFuzzer targets over the public inputs (docs/reliability.md), built in the fuzzing
# configuration only (sanitizers.cmake). Each target has a CTest smoke run under the label `fuzz`
# (STATIC_FRICTION_FUZZ_SECONDS each, 20 s by default); scripts/fuzz_campaign.sh runs them longer.

# The plugin's sources as a static library: the sanitizer runtime lives in the executable, so the
# shared library's link with -Wl,--no-undefined cannot be kept in this configuration.
file(GLOB FUZZ_PLUGIN_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/friction_law/src/runtime/*.cpp
     ${PROJECT_SOURCE_DIR}/friction_law/src/capi/*.cpp ${PROJECT_SOURCE_DIR}/friction_law/interfaces/*.cpp)
add_library(fuzz_plugin STATIC ${FUZZ_PLUGIN_SOURCES})
# The kernels' rounding rules (no fused multiply-add) as in the library (friction_law/CMakeLists.txt).
set_source_files_properties(${FRICTION_LAW_KERNEL_SOURCES} PROPERTIES COMPILE_OPTIONS "${FRICTION_LAW_KERNEL_OPTIONS}")
target_include_directories(fuzz_plugin PUBLIC ${PROJECT_SOURCE_DIR}/friction_law/include)
target_link_libraries(fuzz_plugin PRIVATE nlohmann_json::nlohmann_json)

# The model and fit sources the height-map and sweep-configuration targets reach, and no others:
# each instrumented file costs a minute of the CI's compile time, and the fuzz stage must stay short.
set(_model ${PROJECT_SOURCE_DIR}/friction_law/src/model)
add_library(fuzz_model STATIC
  ${_model}/height_map.cpp ${_model}/height_map_io.cpp ${_model}/height_map_ascii.cpp ${_model}/height_map_gsf.cpp
  ${_model}/height_map_xyz.cpp ${PROJECT_SOURCE_DIR}/friction_law/src/errors/input_error.cpp ${_model}/viscoelastic.cpp ${_model}/interfacial_layer.cpp
  ${PROJECT_SOURCE_DIR}/friction_law/src/fit/sweep_config.cpp)
target_include_directories(fuzz_model PUBLIC ${PROJECT_SOURCE_DIR}/friction_law/include)
target_link_libraries(fuzz_model PUBLIC fuzz_plugin Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)

set(STATIC_FRICTION_FUZZ_SECONDS 20 CACHE STRING "Length of each fuzz smoke test [s]")
set(_seeds ${CMAKE_CURRENT_SOURCE_DIR}/seeds)

# add_fuzz_target(<name> <library> [seed directories...]): <name>.cpp -> executable <name>, and
# the smoke test fuzz_<name>, which writes the inputs it finds to build-fuzz/tests/fuzz/corpus/<name>
# and a failing input to build-fuzz/fuzz-findings/<name>/.
function(add_fuzz_target name library)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${library})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE LAWS_DIR="${FRICTION_LAW_LAWS_DIR}"
                                             FUZZ_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
  set(findings ${PROJECT_BINARY_DIR}/fuzz-findings/${name})
  file(MAKE_DIRECTORY ${corpus} ${findings})
  add_test(NAME fuzz_${name}
    COMMAND ${name} -max_total_time=${STATIC_FRICTION_FUZZ_SECONDS} -seed=1 -timeout=10 -rss_limit_mb=2048
            -print_final_stats=1 -artifact_prefix=${findings}/ ${corpus} ${ARGN})
  set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz TIMEOUT 300)
endfunction()

add_fuzz_target(law_reader_fuzz fuzz_plugin ${FRICTION_LAW_LAWS_DIR} ${_seeds}/law_reader)
add_fuzz_target(capi_fuzz fuzz_plugin)
add_fuzz_target(abaqus_fuzz fuzz_plugin)
add_fuzz_target(height_map_fuzz fuzz_model ${_seeds}/height_map)
add_fuzz_target(sweep_config_fuzz fuzz_model ${PROJECT_SOURCE_DIR}/friction_law/sweeps)
