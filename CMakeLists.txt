cmake_minimum_required(VERSION 3.22)
project(tamp_testbed VERSION 0.1.0 LANGUAGES CXX)

# TMP-IDAN vs a grounded PDDL A* baseline on one geometric backend.
# Layout and dependency direction: docs/architecture.md.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TAMP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TAMP_BUILD_TESTS "Build the GoogleTest suites" ON)
option(TAMP_GEOMETRIC_TESTS "Build the slow tests labelled geometric (motion planning and simulation)" ON)
option(TAMP_BUILD_BENCH "Build the Google Benchmark suites" ON)
option(TAMP_WERROR "Treat warnings in the project's own code as errors" ON)

# Warnings apply to our targets only (tamp_warnings); third-party headers come in as SYSTEM.
add_library(tamp_warnings INTERFACE)
# Fast Downward's extra warnings: a base class without a virtual destructor, a silent
# double -> float narrowing, and a non-static free function that no header declares.
target_compile_options(tamp_warnings INTERFACE -Wall -Wextra -Wpedantic -Wnon-virtual-dtor
                                               -Wfloat-conversion -Wmissing-declarations)
if(TAMP_WERROR)
  target_compile_options(tamp_warnings INTERFACE -Werror)
endif()
# GCC 12 reports -Wrestrict inside libstdc++ for `"literal" + std::string` at -O2/-O3, a known
# false positive (GCC bug 105329, fixed in GCC 13); it says nothing about our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(tamp_warnings INTERFACE -Wno-restrict)
endif()
if(TAMP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(TampDependencies)

# Where the domain files live, so binaries find them from any working directory.
set(TAMP_DOMAINS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/domains)

# One library per module, in dependency order.
add_subdirectory(common)
add_subdirectory(idan)
add_subdirectory(baseline_pddl)
add_subdirectory(geometry)
add_subdirectory(domains)
add_subdirectory(apps)

if(TAMP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TAMP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
