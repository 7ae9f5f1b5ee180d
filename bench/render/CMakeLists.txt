tamp_add_bench(bench_render SOURCES bench_render.cpp LIBS tamp_render tamp::domains)
