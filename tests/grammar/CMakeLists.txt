iinv_add_test(grammar_test
  SOURCES test_support.cpp declarations_test.cpp programs_test.cpp errors_test.cpp conformance_test.cpp
  LIBS iinv_grammar)
# Broken declarations end in elab (no follow-on errors at their uses): a binary of its own, so the pure
# grammar tests above need no calculus.
iinv_add_test(broken_declarations_test
  SOURCES test_support.cpp broken_declarations_test.cpp
  LIBS iinv_grammar iinv_elab)
