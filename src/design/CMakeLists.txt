# Design queries: the least teams from a catalogue that run a task, with kernel-checked certificates that
# each serves and checked team trees that nothing cheaper does. Uses the prover's public search and the
# kernel's tree check; the team price bound and its checker live here (docs/design.md).
add_library(iinv_design STATIC team_problem.cpp team_channels.cpp team_tree.cpp team_bound.cpp team_check.cpp team_lp.cpp
  team_pricer.cpp team_search.cpp team_ties.cpp front.cpp design_check.cpp design_json.cpp design_text.cpp front_picture.cpp)
target_include_directories(iinv_design PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(iinv_design PUBLIC iinv_prover iinv_elab iinv_driver iinv_report PRIVATE iinv_plot iinv_warnings PkgConfig::CLP)
