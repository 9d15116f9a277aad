# RapidCheck property tests: composition laws, kernel acceptance and rejection, prover vs brute force.
find_package(rapidcheck CONFIG QUIET)
if(rapidcheck_FOUND)
  iinv_add_test(property_test SOURCES random_specs.cpp laws_test.cpp certificates_test.cpp budget_test.cpp
    LIBS iinv_driver iinv_codec rapidcheck rapidcheck_gtest)
  target_include_directories(property_test PRIVATE ${CMAKE_SOURCE_DIR}/tests)
else()
  message(STATUS "rapidcheck not found: property tests are not built")
endif()
