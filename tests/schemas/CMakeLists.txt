# The JSON that iinv emits (reports and certificates) validated against schemas/ with python3-jsonschema.
find_package(Python3 COMPONENTS Interpreter QUIET)
if(TARGET iinv AND Python3_FOUND)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import jsonschema" RESULT_VARIABLE no_jsonschema OUTPUT_QUIET ERROR_QUIET)
  if(no_jsonschema EQUAL 0)
    file(GLOB schema_inputs ${IINV_CONFORMANCE_DIR}/calculus/*.iinv ${CMAKE_SOURCE_DIR}/specs/*.iinv)
    # The external conformance suite (IINV_CONFORMANCE_DIR) is optional (a clone has only specs/); when it is
    # there, its specs and one input with errors (so diagnostics in the report are validated too) join in.
    set(several_errors ${IINV_CONFORMANCE_DIR}/errors/several_errors.iinv)
    if(EXISTS ${several_errors})
      list(APPEND schema_inputs ${several_errors})
    endif()
    add_test(NAME json_schemas
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/validate.py $<TARGET_FILE:iinv>
              ${CMAKE_SOURCE_DIR}/schemas ${schema_inputs})
    set_tests_properties(json_schemas PROPERTIES TIMEOUT 300)
    # `iinv design --format json` on the bundled design spec: its declarations and a query with ties.
    add_test(NAME design_json_schema
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/validate_design.py $<TARGET_FILE:iinv>
              ${CMAKE_SOURCE_DIR}/schemas ${CMAKE_SOURCE_DIR}/specs/design.iinv asynch-online@couch-lab
              pusher-steerer@cornell-lab synch-online@radio-lab)
    set_tests_properties(design_json_schema PROPERTIES TIMEOUT 60)
  else()
    message(STATUS "python3-jsonschema not found: the json_schemas test is not registered")
  endif()
endif()
