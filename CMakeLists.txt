cmake_minimum_required(VERSION 3.25)
project(iinv VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Information invariants for distributed robot manipulation")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(IINV_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(IINV_BUILD_TESTS "Build the test suite" ON)
option(IINV_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(IINV_BUILD_FUZZ "Build libFuzzer targets (clang only)" OFF)
option(IINV_BUILD_SIM "Build the Bullet simulator" ON)
option(IINV_WITH_MPI "Let `mpirun -np N iinv sim ...` split a campaign across ranks (Open MPI)" OFF)
option(IINV_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)

include(cmake/Warnings.cmake)
include(cmake/Dependencies.cmake)

# grammar/ depends on ast only, so it comes first; src/ holds the rest of the library.
add_subdirectory(grammar)
add_subdirectory(src)
if(IINV_BUILD_SIM AND EXISTS ${CMAKE_SOURCE_DIR}/sim/CMakeLists.txt)
  add_subdirectory(sim)
endif()
add_subdirectory(src/cli)

if(IINV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(IINV_BUILD_FUZZ AND EXISTS ${CMAKE_SOURCE_DIR}/tests/fuzz/CMakeLists.txt)
  add_subdirectory(tests/fuzz)
endif()
if(IINV_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(TARGET iinv)
  include(cmake/Packaging.cmake)
endif()
