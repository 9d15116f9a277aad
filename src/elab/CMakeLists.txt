# Elaboration: imports, names, checks, and lowering the AST to the calculus.
add_library(iinv_elab STATIC
  loader.cpp model.cpp elaborate.cpp names.cpp resources.cpp skills.cpp lower_program.cpp robots.cpp
  protocols.cpp claims.cpp parts.cpp catalogues.cpp)
target_include_directories(iinv_elab PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# iinv_mems (geometry only: Eigen) validates part polygons where they are declared.
target_link_libraries(iinv_elab PUBLIC iinv_ast iinv_calculus iinv_grammar iinv_scenario PRIVATE iinv_mems iinv_warnings)
