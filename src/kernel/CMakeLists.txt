# The kernel depends on the calculus alone: it checks certificates as C++ values; reading them is src/codec's.
add_library(iinv_kernel STATIC kernel.cpp)
target_include_directories(iinv_kernel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(iinv_kernel PUBLIC iinv_calculus PRIVATE iinv_warnings)
