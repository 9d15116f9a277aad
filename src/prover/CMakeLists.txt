# The prover searches; every certificate it emits goes through the kernel before a verdict is printed.
# CLP (COIN-OR's LP solver) finds the dual prices of the price bound; the kernel only evaluates them.
add_library(iinv_prover STATIC search.cpp branching.cpp lp_relaxation.cpp least_list.cpp cover_generation.cpp claims.cpp certificate_trim.cpp)
target_include_directories(iinv_prover PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(iinv_prover PUBLIC iinv_kernel PRIVATE iinv_warnings PkgConfig::CLP)
