tamp_add_bench(bench_domains SOURCES bench_clutter.cpp bench_clutter_kb.cpp LIBS tamp::domains)
tamp_add_bench(bench_allocation SOURCES bench_allocation.cpp LIBS tamp::domains)
