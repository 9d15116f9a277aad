# Unit tests per module, golden spec tests, CLI tests. Each folder registers its own GoogleTest binaries.
include(GoogleTest)

# An optional external conformance suite (decided specs in calculus/, located errors in errors/). Tests that
# read it skip, and say so, when it is absent; a clone of this repository alone has only specs/ and tests/.
set(IINV_CONFORMANCE_DIR "${CMAKE_SOURCE_DIR}/../shared/conformance" CACHE PATH
    "An external conformance suite to test against (skipped when absent)")

# iinv_add_test(NAME SOURCES... LIBS ...): one GoogleTest binary, discovered by ctest.
function(iinv_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main iinv_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    IINV_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    IINV_CONFORMANCE_DIR="${IINV_CONFORMANCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  get_filename_component(dir_name ${dir} NAME)
  # Fuzz targets need clang and their own preset; the top level adds them (IINV_BUILD_FUZZ).
  # The simulator's tests exist only with the simulator (IINV_BUILD_SIM).
  if(dir_name STREQUAL "sim" AND NOT TARGET iinv_sim)
    continue()
  endif()
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt AND NOT dir_name STREQUAL "fuzz")
    add_subdirectory(${dir})
  endif()
endforeach()
