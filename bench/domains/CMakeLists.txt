tamp_add_bench(bench_domains SOURCES bench_clutter.cpp LIBS tamp::domains)
