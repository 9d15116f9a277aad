# The diagnostic code registry against the source, the docs and the tests.
iinv_add_test(codes_test SOURCES codes_test.cpp deep_program_test.cpp LIBS iinv_driver)
# Positions, the printer, sorting and "did you mean", worked by hand.
iinv_add_test(diag_test SOURCES diagnostics_test.cpp LIBS iinv_diag)
