# A scenario's keys, units and ranges, and the settings they make: plain checks with no physics, run by
# elaboration, so that `iinv check` validates every scenario whether or not the simulator is built.
add_library(iinv_scenario STATIC scenario.cpp scenario_entries.cpp)
target_include_directories(iinv_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(iinv_scenario PUBLIC iinv_ast PRIVATE iinv_warnings)
