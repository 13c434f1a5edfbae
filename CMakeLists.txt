cmake_minimum_required(VERSION 3.25)
# PCL's io component needs the C language enabled (DESIGN.md, Dependencies).
project(tandem VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TANDEM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TANDEM_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(TANDEM_BUILD_TESTS "Build the GoogleTest suites" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

include(cmake/tandem.cmake)

find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)

# One library per folder of DESIGN.md's table, in dependency order. A folder joins
# the build when its issue lands; the table in DESIGN.md is the plan.
foreach(folder common site terrain hal twin sensing executor planner rehearsal render)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt")
    add_subdirectory(${folder})
  endif()
endforeach()
add_subdirectory(apps)

if(TANDEM_BUILD_TESTS)
  enable_testing()
endif()
if(TANDEM_FUZZ OR TANDEM_BUILD_TESTS)
  add_subdirectory(fuzz)
endif()

# Benchmarks measure optimised code; under the sanitizers they would only cost CI time.
if(TANDEM_BUILD_TESTS AND NOT TANDEM_SANITIZE)
  add_subdirectory(bench)
endif()
if(TANDEM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
