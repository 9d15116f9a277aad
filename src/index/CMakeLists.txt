# Where each name of a program is declared and used, read off the syntax trees: the language server's
# navigation and the command line's unused-declaration lint share it.
add_library(iinv_index STATIC name_walk.cpp name_uses.cpp symbol_index.cpp)
target_include_directories(iinv_index PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(iinv_index PUBLIC iinv_ast PRIVATE iinv_warnings)
