# Benchmarks of the core: parse+check throughput, array scaling, exact least additions against brute
# force and against CBC (an integer-programming encoding of the same problem). Each reports its ratio.
iinv_add_bench(core_bench SOURCES main.cpp instances.cpp large_spec.cpp throughput_bench.cpp array_bench.cpp covering_bench.cpp LIBS iinv_driver)
target_include_directories(core_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR})
find_program(IINV_CBC cbc)
if(IINV_CBC)
  target_compile_definitions(core_bench PRIVATE IINV_CBC="${IINV_CBC}")
endif()
