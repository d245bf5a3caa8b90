cmake_minimum_required(VERSION 3.25)
project(static_friction VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(STATIC_FRICTION_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(STATIC_FRICTION_TESTS "Build the GoogleTest suite" ON)
option(STATIC_FRICTION_BENCHMARKS "Build the Google Benchmark programs" ON)
option(STATIC_FRICTION_FUZZ "Build the libFuzzer targets of tests/fuzz, everything under ASan and UBSan (clang)" OFF)
if(STATIC_FRICTION_FUZZ)
  include(tests/fuzz/sanitizers.cmake)
endif()

# Every executable lands in build/bin, so the README and scripts have one place to look.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

add_library(project_warnings INTERFACE)
target_compile_options(project_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${STATIC_FRICTION_WERROR}>:-Werror>
  # GCC 12 reports a false -Wrestrict inside libstdc++ for `"literal" + std::string` at -O2
  # (GCC bug 105329, fixed in GCC 13); nothing in this project's code can address it.
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)

include(GNUInstallDirs)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)

add_subdirectory(friction_law)
add_subdirectory(fe_demo)
include(cmake/StaticFrictionInstall.cmake)
include(cmake/StaticFrictionPackaging.cmake)

if(STATIC_FRICTION_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(STATIC_FRICTION_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()

if(STATIC_FRICTION_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
