# The driver: one program from files to kernel-checked verdicts, shared by the CLI and the tests.
add_library(iinv_driver STATIC check.cpp decide_in_parallel.cpp additions_lint.cpp)
target_include_directories(iinv_driver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(iinv_driver PUBLIC iinv_frontend iinv_prover PRIVATE iinv_codec iinv_warnings Threads::Threads)
