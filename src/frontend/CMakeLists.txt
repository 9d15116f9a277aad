# The front end every tool shares: a program loaded, elaborated and linted, its names indexed for lookups
# by position, and a workspace that re-parses only the files an edit changed.
add_library(iinv_frontend STATIC program.cpp workspace.cpp)
target_include_directories(iinv_frontend PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(iinv_frontend PUBLIC iinv_elab iinv_index iinv_lint PRIVATE iinv_grammar iinv_warnings)
