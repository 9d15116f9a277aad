# Runs the built `iinv` binary on temporary specs: exit codes, output formats, certificates, -o, --affected-by;
# and, with the simulator, `iinv sim` shards and merging.
if(TARGET iinv)
  iinv_add_test(cli_test SOURCES cli_test.cpp LIBS nlohmann_json::nlohmann_json)
  target_compile_definitions(cli_test PRIVATE IINV_BINARY="$<TARGET_FILE:iinv>")
  add_dependencies(cli_test iinv)
endif()
if(TARGET iinv AND TARGET iinv_sim)
  iinv_add_test(sim_cli_test SOURCES sim_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
  target_compile_definitions(sim_cli_test PRIVATE IINV_BINARY="$<TARGET_FILE:iinv>")
  add_dependencies(sim_cli_test iinv)
endif()
