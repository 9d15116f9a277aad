# The X3 rules compile in one translation unit (parse.cpp); everything else sees parse.hpp only.
# lexical.cpp, recovery.cpp and broken.cpp hold the plain-text parts (tokens, recovery, messages) without Spirit.
add_library(iinv_grammar STATIC parse.cpp lexical.cpp recovery.cpp broken.cpp)
target_include_directories(iinv_grammar PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/.. ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(iinv_grammar PUBLIC iinv_ast PRIVATE Boost::boost iinv_warnings)
