# The command line: a library of subcommands (tested directly) and a thin executable. Every subcommand's
# options and output live here, the `mems` and `sim` families too (cli/mems/, cli/sim/); what they run is
# the libraries' (iinv_mems, iinv_sim), which know nothing of CLI11.
add_library(iinv_cli STATIC common.cpp progress.cpp certificate_origin.cpp check_command.cpp check_output.cpp prove_command.cpp
  describe_commands.cpp verify_command.cpp explain_command.cpp output_format.cpp design_command.cpp
  lsp_command.cpp fmt_command.cpp manual_command.cpp subcommands.cpp
  mems/mems_command.cpp mems/part_options.cpp mems/mems_figures.cpp mems/equilibria_command.cpp
  mems/plan_command.cpp mems/simulate_command.cpp mems/sort_command.cpp)
target_include_directories(iinv_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(iinv_cli PUBLIC iinv_report CLI11::CLI11
                      PRIVATE iinv_mems iinv_plot iinv_design iinv_lsp iinv_format nlohmann_json::nlohmann_json iinv_warnings)

# `iinv sim ...` only when the simulator is built (IINV_BUILD_SIM); otherwise there is no such command.
if(TARGET iinv_sim)
  target_sources(iinv_cli PRIVATE sim/sim_command.cpp sim/sim_io.cpp sim/pusher_steerer_commands.cpp
    sim/merge_command.cpp sim/spec_options.cpp sim/spec_run_commands.cpp sim/sim_check_command.cpp
    sim/swap_command.cpp sim/push_command.cpp)
  target_link_libraries(iinv_cli PRIVATE iinv_sim)
  target_compile_definitions(iinv_cli PRIVATE IINV_HAVE_SIM=1)
else()
  target_sources(iinv_cli PRIVATE sim/sim_absent.cpp)
endif()

add_executable(iinv main.cpp)
target_compile_definitions(iinv PRIVATE IINV_VERSION="${PROJECT_VERSION}")
target_link_libraries(iinv PRIVATE iinv_cli iinv_warnings)

# The manual page and shell completions, written by the built binary from its own command definitions
# (`iinv man`, `iinv completion SHELL`), so they never fall behind the commands; installed by cmake/Packaging.cmake.
set(iinv_manual_files ${CMAKE_CURRENT_BINARY_DIR}/iinv.1 ${CMAKE_CURRENT_BINARY_DIR}/iinv.bash
                      ${CMAKE_CURRENT_BINARY_DIR}/_iinv ${CMAKE_CURRENT_BINARY_DIR}/iinv.fish)
add_custom_command(OUTPUT ${iinv_manual_files}
  COMMAND iinv man -o iinv.1
  COMMAND iinv completion bash -o iinv.bash
  COMMAND iinv completion zsh -o _iinv
  COMMAND iinv completion fish -o iinv.fish
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DEPENDS iinv VERBATIM)
add_custom_target(iinv_manual ALL DEPENDS ${iinv_manual_files})
