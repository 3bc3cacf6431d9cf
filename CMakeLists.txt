cmake_minimum_required(VERSION 3.20)
project(fsci LANGUAGES CXX)

# Release by default: every figure the benchmarks print is meant for an optimised build.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FSCI_BUILD_TESTS "Build the unit tests" ON)
option(FSCI_BUILD_BENCHMARKS "Build the benchmarks (needs deal.II for the peer figure)" ON)

if(FSCI_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

add_subdirectory(transfer_lib)
# The exchange and the acceleration of the coupled Picard loop.
add_subdirectory(coupler)
# The OpenFOAM-free half of the fictitious-domain fvOptions (wmake builds the
# library itself): its unit tests.
if(FSCI_BUILD_TESTS)
  add_subdirectory(openfoam_cases/src/fictitiousDomain/tests)
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/solid_dealii/CMakeLists.txt)
  add_subdirectory(solid_dealii)
endif()
# The solid side of a coupled run (fsci-coupled-solid) needs both the coupler
# and the deal.II solid.
if(TARGET fsci_solid)
  add_subdirectory(coupler/solid_driver)
endif()
