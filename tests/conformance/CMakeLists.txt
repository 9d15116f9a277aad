# The external conformance suite (IINV_CONFORMANCE_DIR): verdicts, the R*/k* comments, and the error cases.
iinv_add_test(conformance_test
  SOURCES least_comments.cpp calculus_cases_test.cpp error_cases_test.cpp
  LIBS iinv_driver)
