# The resource calculus: knows nothing of syntax, the prover or the kernel.
add_library(iinv_calculus STATIC
  resources.cpp skills.cpp demand.cpp hitting_space.cpp cover.cpp signature_cover.cpp signature.cpp cover_memo.cpp channels.cpp covering.cpp covering_price_bound.cpp covering_price_ascent.cpp priced_covers.cpp bound_tree.cpp)
target_include_directories(iinv_calculus PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(iinv_calculus PUBLIC fmt::fmt PRIVATE iinv_warnings)
