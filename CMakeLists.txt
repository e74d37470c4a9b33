cmake_minimum_required(VERSION 3.25)
project(offroad-planner VERSION 0.1.0 DESCRIPTION "Offline route planner for off-road vehicles" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OFFROAD_BUILD_TESTS "Build the test suite" ON)
option(OFFROAD_BUILD_GUI "Build the Qt6 desktop application" ON)
option(OFFROAD_WERROR "Treat warnings as errors" OFF)
option(OFFROAD_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang; the fuzz preset)" OFF)

set(OFFROAD_WARNINGS -Wall -Wextra -Wpedantic)
if(OFFROAD_WERROR)
  list(APPEND OFFROAD_WARNINGS -Werror)
endif()

# --- dependencies (all from Debian packages: tools/setup-deps.sh) ---
find_package(GDAL CONFIG REQUIRED)
find_package(Boost 1.74 REQUIRED)                  # Geometry, R-tree (header-only)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nanoflann REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian's omplConfig.cmake names Boost components that are not installed: use pkg-config.
pkg_check_modules(OMPL REQUIRED IMPORTED_TARGET ompl)

set(OFFROAD_DEMO_DIR ${CMAKE_BINARY_DIR}/demo CACHE PATH "Where the build writes the demo map")

add_subdirectory(planner_core)
add_subdirectory(tools)
if(OFFROAD_BUILD_GUI)
  add_subdirectory(widgets)   # before app/: the GUI executable links it
  add_subdirectory(translations)
endif()
add_subdirectory(app)
add_subdirectory(bench)
add_subdirectory(resources)

if(OFFROAD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(OFFROAD_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

add_subdirectory(packaging)
