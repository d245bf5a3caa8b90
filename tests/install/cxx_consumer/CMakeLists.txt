# A downstream C++ project that knows static_friction only through find_package: one program on
# the shared plugin (C API) and one on the static C++ runtime.
cmake_minimum_required(VERSION 3.25)
project(static_friction_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# The version asked for; the downstream test also asks for 1.0, which SameMajorVersion must refuse.
set(REQUIRED_VERSION 0.1 CACHE STRING "static_friction version to ask find_package for")
find_package(static_friction ${REQUIRED_VERSION} CONFIG REQUIRED)

add_executable(capi_consumer capi_consumer.cpp)
target_link_libraries(capi_consumer PRIVATE static_friction::static_friction)
target_compile_definitions(capi_consumer PRIVATE LAWS_DIR="${static_friction_LAWS_DIR}")

add_executable(runtime_consumer runtime_consumer.cpp)
target_link_libraries(runtime_consumer PRIVATE static_friction::runtime)
target_compile_definitions(runtime_consumer PRIVATE LAWS_DIR="${static_friction_LAWS_DIR}")
