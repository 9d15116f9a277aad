iinv_add_test(grammar_test
  SOURCES test_support.cpp declarations_test.cpp programs_test.cpp errors_test.cpp conformance_test.cpp
  LIBS iinv_grammar)
