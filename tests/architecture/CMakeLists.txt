# The module boundaries of cmake/ModuleBoundaries.cmake: the tree keeps them (configure checks it too), and a
# fixture that breaks one (the kernel including a prover header) is refused with the file and the rule named.
add_test(NAME module_boundaries_hold
  COMMAND ${CMAKE_COMMAND} -DIINV_BOUNDARIES_ROOT=${CMAKE_SOURCE_DIR} -P ${CMAKE_SOURCE_DIR}/cmake/ModuleBoundaries.cmake)
add_test(NAME module_boundaries_refuse_a_forbidden_include
  COMMAND ${CMAKE_COMMAND} -DIINV_BOUNDARIES_ROOT=${CMAKE_CURRENT_SOURCE_DIR}/forbidden
          -P ${CMAKE_SOURCE_DIR}/cmake/ModuleBoundaries.cmake)
set_tests_properties(module_boundaries_refuse_a_forbidden_include PROPERTIES
  # CMake wraps the message's lines, so words are matched across any run of blanks.
  PASS_REGULAR_EXPRESSION "src/kernel/uses_prover.cpp:[ \n]+'#include[ \n]+\"prover/search.hpp\"':[ \n]+module[ \n]+'kernel'[ \n]+may[ \n]+not[ \n]+use[ \n]+module[ \n]+'prover'")
