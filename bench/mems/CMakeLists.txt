# MEMS benchmarks: planning time by polygon size; array steps/s, scanline against the naive baseline.
iinv_add_bench(mems_bench SOURCES mems_bench.cpp LIBS iinv_mems)
