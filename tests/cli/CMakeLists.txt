# Runs the built `iinv` binary on temporary specs: exit codes, output formats, certificates, -o, --affected-by.
if(TARGET iinv)
  iinv_add_test(cli_test SOURCES cli_test.cpp LIBS nlohmann_json::nlohmann_json)
  target_compile_definitions(cli_test PRIVATE IINV_BINARY="$<TARGET_FILE:iinv>")
  add_dependencies(cli_test iinv)
endif()
