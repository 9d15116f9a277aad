# The library modules, in dependency order (diag <- ast <- grammar; calculus <- kernel <- prover; kernel <- codec,
# certificates as JSON; elab uses ast + calculus; the
# front end (loading, elaboration, lints, the index of names) under driver, sim and lsp; report and cli on top). Each folder declares its own target.
add_library(iinv_diag STATIC diag/source_file.cpp diag/diagnostics.cpp diag/edit_distance.cpp diag/codes.cpp)
target_include_directories(iinv_diag PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(iinv_diag PUBLIC fmt::fmt PRIVATE iinv_warnings)

add_library(iinv_ast INTERFACE)
target_link_libraries(iinv_ast INTERFACE iinv_diag)

add_subdirectory(plot)
foreach(module format index scenario calculus kernel codec prover elab lint frontend driver report design mems lsp)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
