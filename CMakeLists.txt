cmake_minimum_required(VERSION 3.16)
project(bgonav VERSION 0.1.0 LANGUAGES CXX)

# Data flows one way through the modules, and the link graph says so:
#   world (FCL obstacles, map loaders)  <-  ompl_plugins (planners, OMPL validity on a world)
#   world                               <-  dwa (local controllers: points + a world, no OMPL)
#   ompl_plugins + dwa                  <-  harness (simulation, metrics, JSON/SVG, `bgonav` tool)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")

option(BGONAV_BUILD_TESTS "Build the unit tests" ON)
option(BGONAV_BUILD_BENCHMARKS "Build the benchmark programs" ON)
# The public benchmark maps (Moving AI, ETH forest) the tests, maps/ and benchmarks read; see data/README.md.
set(BGONAV_DATA_DIR "${PROJECT_SOURCE_DIR}/data")

set(BGONAV_WARNINGS -Wall -Wextra)

# libFuzzer targets of the parsers (tests/fuzz/targets): every library is then built instrumented for coverage and
# with AddressSanitizer and UndefinedBehaviorSanitizer, so use a build folder of its own (scripts/test.sh does).
option(BGONAV_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)
if(BGONAV_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "BGONAV_BUILD_FUZZERS needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

include(BgonavDependencies)
include(BgonavLibrary)

add_subdirectory(world)
add_subdirectory(ompl_plugins)
add_subdirectory(dwa)
add_subdirectory(harness)

if(BGONAV_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(BGONAV_BUILD_BENCHMARKS AND EXISTS "${PROJECT_SOURCE_DIR}/benchmarks/CMakeLists.txt")
  add_subdirectory(benchmarks)
endif()

if(TARGET bgonav::world)
  install(EXPORT bgonavTargets NAMESPACE bgonav:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bgonav)
endif()
configure_package_config_file(cmake/bgonavConfig.cmake.in
  "${PROJECT_BINARY_DIR}/bgonavConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bgonav)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/bgonavConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${PROJECT_BINARY_DIR}/bgonavConfig.cmake"
  "${PROJECT_BINARY_DIR}/bgonavConfigVersion.cmake"
  cmake/BgonavDependencies.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bgonav)
