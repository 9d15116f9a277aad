# Golden spec tests: accept/ must check with exit 0; reject/ must fail with exactly the diagnostics in
# NAME.expected (exit 2). Every spec in specs/ is a test too (exit 0: every claim as written).
function(iinv_add_golden_test name file exit_code)
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -DIINV=$<TARGET_FILE:iinv> -DFILE=${file} -DEXPECT_EXIT=${exit_code}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_golden.cmake)
endfunction()

file(GLOB accept_specs ${CMAKE_CURRENT_SOURCE_DIR}/accept/*.iinv)
foreach(f ${accept_specs})
  get_filename_component(n ${f} NAME_WE)
  iinv_add_golden_test(golden.accept.${n} ${f} 0)
endforeach()

file(GLOB reject_specs ${CMAKE_CURRENT_SOURCE_DIR}/reject/*.iinv)
foreach(f ${reject_specs})
  get_filename_component(n ${f} NAME_WE)
  iinv_add_golden_test(golden.reject.${n} ${f} 2)
endforeach()

file(GLOB_RECURSE bundled_specs ${CMAKE_SOURCE_DIR}/specs/*.iinv)
foreach(f ${bundled_specs})
  file(RELATIVE_PATH rel ${CMAKE_SOURCE_DIR}/specs ${f})
  string(REPLACE "/" "." n ${rel})
  add_test(NAME spec.${n} COMMAND $<TARGET_FILE:iinv> check ${f})
endforeach()

# The broadcast sizes written in specs/mems.iinv are the ones the MEMS planner derives.
iinv_add_test(specs_test SOURCES mems_spec_test.cpp LIBS iinv_elab iinv_mems)
