# Tests of the MEMS module and of the plotting wrapper it uses.
iinv_add_test(plot_test SOURCES plot_test.cpp LIBS iinv_plot)
iinv_add_test(mems_test SOURCES geometry_test.cpp equilibria_test.cpp bisector_sweep_test.cpp array_test.cpp
  sorting_test.cpp invariance_property_test.cpp degenerate_test.cpp plan_bound_test.cpp array_error_test.cpp
  settle_test.cpp ratchet_rest_test.cpp LIBS iinv_mems rapidcheck rapidcheck_gtest)
