# Unit tests of the prover: least additions on problems solved by hand, alternatives, budgets, grouping,
# set covers whose lists are grown by pricing (against a dynamic program).
iinv_add_test(prover_test SOURCES prover_test.cpp lp_relaxation_test.cpp set_cover_test.cpp LIBS iinv_driver)
target_include_directories(prover_test PRIVATE ${CMAKE_SOURCE_DIR}/tests)
