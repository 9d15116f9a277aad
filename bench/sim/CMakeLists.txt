# Simulator benchmarks: the reorientation scene with and without behaviours, and trials/s at -j1 vs -j2.
if(TARGET iinv_sim)
  iinv_add_bench(sim_bench SOURCES reorientation_bench.cpp LIBS iinv_sim)
  target_compile_definitions(sim_bench PRIVATE IINV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
