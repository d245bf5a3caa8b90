# Speed is measured here, never in timed tests. Results: docs/performance.md.
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE friction_law_model friction_law_runtime benchmark::benchmark project_warnings)
endforeach()

# The plugin benchmark calls the shared library's C API and FRIC, as a solver does.
target_link_libraries(plugin_bench PRIVATE static_friction_plugin)
target_compile_definitions(plugin_bench PRIVATE LAWS_DIR="${FRICTION_LAW_LAWS_DIR}")

# The wisdom generator uses the library's internal FFT wrapper.
target_include_directories(bem_fft_wisdom PRIVATE ${PROJECT_SOURCE_DIR}/friction_law/src/model)
