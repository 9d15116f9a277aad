# Design queries: catalogue and design declarations, fronts against brute force, checkers against edits.
iinv_add_test(design_test SOURCES design_elab_test.cpp design_front_test.cpp design_mutation_test.cpp
  design_ties_test.cpp design_channels_test.cpp design_bound_test.cpp design_pricer_test.cpp
  LIBS iinv_design iinv_driver)
target_include_directories(design_test PRIVATE ${CMAKE_SOURCE_DIR}/tests)
# The command end to end on the bundled spec: every design as written (exit 0).
if(TARGET iinv)
  add_test(NAME design_cli_bundled_spec COMMAND $<TARGET_FILE:iinv> design -f ${CMAKE_SOURCE_DIR}/specs/design.iinv)
endif()
# `iinv check` on design declarations, through the binary (exit codes and the three formats).
if(TARGET iinv)
  iinv_add_test(design_cli_test SOURCES design_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
  target_include_directories(design_cli_test PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(design_cli_test PRIVATE IINV_BINARY="$<TARGET_FILE:iinv>")
  add_dependencies(design_cli_test iinv)
endif()
