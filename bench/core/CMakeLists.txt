# Benchmarks of the core: parse+check throughput, array scaling, exact least additions against brute
# force and against CBC (an integer-programming encoding of the same problem). Each reports its ratio.
iinv_add_bench(core_bench SOURCES main.cpp instances.cpp large_spec.cpp check_spec.cpp fresh_process_peak.cpp throughput_bench.cpp threads_bench.cpp array_bench.cpp covering_bench.cpp refutation_bench.cpp LIBS iinv_driver iinv_report)
target_include_directories(core_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR})
# CBC (coinor-libcbc-dev) runs in this process, so its time is its solve alone.
pkg_check_modules(CBC IMPORTED_TARGET cbc osi-clp)
if(CBC_FOUND)
  target_link_libraries(core_bench PRIVATE PkgConfig::CBC)
  # The set cover and large reductions against CBC on the placement integer program.
  target_sources(core_bench PRIVATE set_cover_spec.cpp placement_ilp.cpp set_cover_bench.cpp reduction_spec.cpp reduction_bench.cpp)
  target_compile_definitions(core_bench PRIVATE IINV_HAVE_CBC=1)
else()
  target_compile_definitions(core_bench PRIVATE IINV_HAVE_CBC=0)
endif()
